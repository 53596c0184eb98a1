// The trainee's screens (docs/screens.md), for a browser in kiosk mode on a
// projector or monitor:
//   /screen/NAME              one channel, full screen, at the channel's full rate
//   /screen/NAME?group=A,B    the same, held in step with channels A and B
//                             (one kiosk per projector of a 270 deg view)
//   /screens/BOAT             the boat's helm channels side by side, left to
//                             right by yaw (one 3840x1024 display), in step
//                             (?channels=A,B,C to name them, ?camera=chase)
// Frames come from the server's relay (SubscribeVideo with max_fps 0: every
// frame); the newest waits, never a backlog. "s" shows the stats overlay,
// "i" the caption, "f" or a click asks for full screen.
import type { ChannelFrame, ChannelList, State } from "../gen/coxswain_pb.ts";
import { StationLink, nameFromPath, percentile } from "../station/link.ts";
import { chooseInStep, kKeep, spreadS } from "./sync.ts";
import "./screen.css";

interface Kept {
  simTimeS: number;
  sequence: bigint;
  receivedMs: number;
  serverMs: number;            // server clock when the server received it (ms)
  decodedMs: number;           // when its bitmap was ready (receivedMs for a neighbour)
  bitmap: ImageBitmap | null;  // null for a neighbour only followed for its sim time
}

class Slot {
  readonly root: HTMLElement;
  readonly canvas: HTMLCanvasElement | null;
  private readonly ctx: CanvasRenderingContext2D | null;
  private readonly caption: HTMLElement;
  private readonly noSignal: HTMLElement;
  private readonly noSignalWhy: HTMLElement;
  frames: Kept[] = [];
  listed = false;          // in the server's channel list
  lastFrameMs = -1e9;      // page clock of the newest frame received
  shownSequence = -1n;
  shown = 0;               // frames drawn
  shownAt: number[] = [];  // page clock of the draws in the last 2 s
  shownSimS = NaN;
  info: { boatId: number; camera: string; yaw: number; width: number; height: number } | null = null;
  private decoding = false;
  private waiting: { f: ChannelFrame; t: number } | null = null;

  constructor(readonly name: string, readonly displayed: boolean) {
    this.root = document.createElement("div");
    this.root.className = "slot";
    this.root.dataset.testid = "screen-slot";
    this.root.dataset.channel = name;
    this.canvas = displayed ? document.createElement("canvas") : null;
    this.ctx = this.canvas?.getContext("2d", { alpha: false }) ?? null;
    this.caption = document.createElement("div");
    this.caption.className = "caption";
    this.caption.dataset.testid = "screen-caption";
    this.noSignal = document.createElement("div");
    this.noSignal.className = "no-signal";
    this.noSignal.dataset.testid = "no-signal";
    const big = document.createElement("div");
    big.className = "big";
    big.textContent = "NO SIGNAL";
    this.noSignalWhy = document.createElement("div");
    this.noSignalWhy.className = "why";
    this.noSignal.append(big, this.noSignalWhy);
    if (this.canvas) this.root.append(this.canvas);
    this.root.append(this.noSignal, this.caption);
  }

  /// A frame arrived: decode it (one decode at a time; a newer frame replaces
  /// the one waiting, so a slow page shows fewer frames, never older ones).
  offer(f: ChannelFrame, t: number): void {
    const newest = this.frames.length ? this.frames[this.frames.length - 1] : null;
    // The channel restarted (sequence back to 1) or the server did (sim time back): start over.
    if (newest && (f.sequence <= newest.sequence || f.simTimeS < newest.simTimeS - 0.5)) this.clear();
    this.lastFrameMs = t;
    this.info = { boatId: f.boatId, camera: f.camera, yaw: f.yawOffsetDeg, width: f.width, height: f.height };
    if (!this.displayed) {
      this.keep({ simTimeS: f.simTimeS, sequence: f.sequence, receivedMs: t, serverMs: nsToMs(f.serverStampNs), decodedMs: t, bitmap: null });
      return;
    }
    if (this.decoding) {
      this.waiting = { f, t };
      return;
    }
    this.decode(f, t);
  }

  private decode(f: ChannelFrame, t: number): void {
    this.decoding = true;
    createImageBitmap(new Blob([f.jpeg as Uint8Array<ArrayBuffer>], { type: "image/jpeg" }))
      .then((bitmap) => {
        const decodedMs = performance.now();
        decodes.push(decodedMs - t);
        this.keep({ simTimeS: f.simTimeS, sequence: f.sequence, receivedMs: t, serverMs: nsToMs(f.serverStampNs), decodedMs, bitmap });
      })
      .catch((e) => console.warn(`channel ${this.name}: frame ${f.sequence} is not a JPEG: ${e}`))
      .finally(() => {
        this.decoding = false;
        const w = this.waiting;
        this.waiting = null;
        if (w) this.decode(w.f, w.t);
      });
  }

  private keep(k: Kept): void {
    const newest = this.frames.length ? this.frames[this.frames.length - 1] : null;
    if (newest && k.sequence <= newest.sequence) {
      k.bitmap?.close();
      return;
    }
    this.frames.push(k);
    while (this.frames.length > kKeep) this.frames.shift()?.bitmap?.close();
  }

  clear(): void {
    for (const k of this.frames) k.bitmap?.close();
    this.frames = [];
    this.shownSequence = -1n;
  }

  /// Draws frame `i` of the kept ones if it is not the one shown; true if drawn.
  show(i: number, now: number): boolean {
    const k = this.frames[i];
    if (!k || k.sequence === this.shownSequence) return false;
    this.shownSequence = k.sequence;
    this.shownSimS = k.simTimeS;
    if (this.canvas && this.ctx && k.bitmap) {
      if (this.canvas.width !== k.bitmap.width || this.canvas.height !== k.bitmap.height) {
        this.canvas.width = k.bitmap.width;
        this.canvas.height = k.bitmap.height;
      }
      this.ctx.drawImage(k.bitmap, 0, 0);
    }
    this.shown++;
    this.shownAt.push(now);
    while (this.shownAt.length && this.shownAt[0] < now - 2000) this.shownAt.shift();
    return true;
  }

  fps(now: number): number {
    const recent = this.shownAt.filter((t) => t >= now - 2000);
    if (recent.length < 2) return 0;
    return (recent.length - 1) / ((recent[recent.length - 1] - recent[0]) / 1000);
  }

  /// The caption, NO SIGNAL and the test-visible attributes.
  update(live: boolean, why: string, boatName: string, now: number): void {
    this.noSignal.hidden = live;
    this.noSignalWhy.textContent = why;
    this.root.dataset.signal = live ? "live" : "none";
    this.root.dataset.shown = String(this.shown);
    this.root.dataset.fps = this.fps(now).toFixed(1);
    this.root.dataset.simTime = Number.isNaN(this.shownSimS) ? "" : this.shownSimS.toFixed(4);
    this.root.dataset.sequence = String(this.shownSequence);
    const i = this.info;
    if (i) {
      this.root.dataset.width = String(i.width);
      this.root.dataset.height = String(i.height);
      const yaw = Math.round(i.yaw);
      const side = yaw === 0 ? "ahead" : yaw < 0 ? `${-yaw}° port` : `${yaw}° starboard`;
      this.caption.textContent = `${boatName || `boat ${i.boatId}`} · ${i.camera} · ${side} · ${this.name}`;
    } else {
      this.caption.textContent = this.name;
    }
  }
}

// ---------------------------------------------------------------- the page

const params = new URLSearchParams(location.search);
const mode = location.pathname.startsWith("/screens/") ? "group" : "single";
const target = nameFromPath();
const camera = params.get("camera") ?? "helm";
const named = (params.get(mode === "group" ? "channels" : "group") ?? "").split(",").map((s) => s.trim()).filter((s) => s);

const root = document.createElement("div");
root.id = "screens";
root.dataset.testid = "screen";
root.dataset.mode = mode;
const statsBox = document.createElement("pre");
statsBox.className = "stats";
statsBox.dataset.testid = "screen-stats";
statsBox.hidden = params.get("stats") !== "1";
const waitingBox = document.createElement("div");
waitingBox.className = "no-signal";
waitingBox.dataset.testid = "no-signal";
waitingBox.innerHTML = `<div class="big">NO SIGNAL</div><div class="why"></div>`;
document.body.append(root, statsBox);
document.title = `${target} — coxswain screen`;

let slots: Slot[] = [];
// State sim time -> when it arrived (page clock) and when the server built it (server clock), ms.
const stateTimes = new Map<number, { t: number; serverMs: number }>();
// page clock - server clock, the least seen (the States' own transit, well under 1 ms on one host):
// maps the server's stamp on a relayed frame onto the page's clock.
let clockOffsetMs = Infinity;
const nsToMs = (ns: bigint): number => Number(ns) / 1e6;
const boatNames = new Map<number, string>();
let linkWhy = "connecting to the server";
let linkUp = false;
let latency: number[] = [];   // ms, State arrival -> frame drawn
let spreads: number[] = [];   // ms, sim-time spread between the screens shown
let inPage: number[] = [];    // ms, frame received -> drawn (decode, hold, display refresh)
let decodes: number[] = [];   // ms, frame received -> its bitmap decoded (incl. waiting for a decode in flight)
let holds: number[] = [];     // ms, bitmap decoded -> drawn (the in-step hold and the display refresh)
// Where the latency goes, by the server's stamps (server clock: exact on any host):
let channelLeg: number[] = [];  // ms, State built -> its frame received by the server (channel: wait, draw, JPEG, send)
let relayLeg: number[] = [];    // ms, frame received by the server -> received by the page (relay, socket, parse)
let groupBoatId = -1;
const yawOf = new Map<string, number>();

function layout(names: string[], displayedNames: string[]): void {
  const old = new Map(slots.map((s) => [s.name, s]));
  slots = names.map((n) => old.get(n) ?? new Slot(n, displayedNames.includes(n)));
  for (const s of old.values()) if (!slots.includes(s)) s.clear();
  root.replaceChildren(...slots.filter((s) => s.displayed).map((s) => s.root));
  if (!slots.some((s) => s.displayed)) root.append(waitingBox);
  for (const s of slots) if (link.isOpen) link.send({ case: "subscribeVideo", value: { channel: s.name, maxFps: 0 } });
}

const link = new StationLink(`screen ${target}`, {
  open() {
    linkUp = true;
    linkWhy = "";
    clockOffsetMs = Infinity;  // a server started again (perhaps on another host) has a clock of its own
    for (const s of slots) link.send({ case: "subscribeVideo", value: { channel: s.name, maxFps: 0 } });
    link.send({ case: "listChannels", value: {} });
  },
  down(why) {
    linkUp = false;
    linkWhy = why;
  },
  message(body, t) {
    if (body.case === "state") onState(body.value, t);
    else if (body.case === "channelFrame") slots.find((s) => s.name === body.value.channel)?.offer(body.value, t);
    else if (body.case === "channelList") onList(body.value);
  },
});

function onState(s: State, t: number): void {
  const serverMs = nsToMs(s.serverStampNs);
  stateTimes.set(s.simTimeS, { t, serverMs });
  if (serverMs > 0) clockOffsetMs = Math.min(clockOffsetMs, t - serverMs);
  if (stateTimes.size > 600) {
    for (const k of stateTimes.keys()) {
      if (stateTimes.size <= 400) break;
      stateTimes.delete(k);
    }
  }
  for (const b of s.boats) boatNames.set(b.id, b.name);
  if (mode === "group" && !named.length) {
    const b = s.boats.find((x) => x.name === target || String(x.id) === target);
    groupBoatId = b ? b.id : -1;
  }
}

function onList(l: ChannelList): void {
  const live = new Set(l.channels.map((c) => c.channel));
  for (const c of l.channels) yawOf.set(c.channel, c.yawOffsetDeg);
  if (mode === "group" && !named.length && groupBoatId >= 0) {
    // The boat's channels of that camera, left to right; gone ones keep their place.
    const mine = l.channels.filter((c) => c.boatId === groupBoatId && c.camera === camera).map((c) => c.channel);
    const names = [...new Set([...slots.map((s) => s.name), ...mine])]
      .sort((a, b) => (yawOf.get(a) ?? 0) - (yawOf.get(b) ?? 0) || a.localeCompare(b));
    if (names.join(",") !== slots.map((s) => s.name).join(",")) layout(names, names);
  }
  for (const s of slots) s.listed = live.has(s.name);
}

if (mode === "single") layout([target, ...named.filter((n) => n !== target)], [target]);
else if (named.length) layout(named, named);
else layout([], []);

function tick(now: number): void {
  const live = slots.map((s) => linkUp && s.listed && now - s.lastFrameMs < 1000);
  const pick = chooseInStep(slots.map((s) => s.frames), live);
  let drew = false;
  slots.forEach((s, i) => {
    if (pick[i] < 0 || !s.displayed) return;
    const k = s.frames[pick[i]];
    if (s.show(pick[i], now)) {
      drew = true;
      const sent = stateTimes.get(k.simTimeS);
      if (sent !== undefined) {
        latency.push(now - sent.t);
        if (sent.serverMs > 0 && k.serverMs > 0) {
          channelLeg.push(k.serverMs - sent.serverMs);
          if (Number.isFinite(clockOffsetMs)) relayLeg.push(k.receivedMs - (k.serverMs + clockOffsetMs));
        }
      }
      inPage.push(now - k.receivedMs);
      holds.push(Math.max(0, performance.now() - k.decodedMs));
    }
  });
  // Neighbours followed only for their time: their chosen frame counts as shown.
  slots.forEach((s, i) => { if (!s.displayed && pick[i] >= 0) s.shownSimS = s.frames[pick[i]].simTimeS; });
  const liveTimes = slots.filter((_, i) => live[i] && pick[i] >= 0).map((s) => s.shownSimS);
  if (drew && liveTimes.length > 1) spreads.push(spreadS(liveTimes) * 1000);
  if (latency.length > 600) latency = latency.slice(-300);
  if (spreads.length > 600) spreads = spreads.slice(-300);
  if (inPage.length > 600) inPage = inPage.slice(-300);
  if (decodes.length > 600) decodes = decodes.slice(-300);
  if (holds.length > 600) holds = holds.slice(-300);
  if (channelLeg.length > 600) channelLeg = channelLeg.slice(-300);
  if (relayLeg.length > 600) relayLeg = relayLeg.slice(-300);
  requestAnimationFrame(tick);
}
requestAnimationFrame(tick);

function why(s: Slot, now: number): string {
  if (!linkUp) return linkWhy;
  if (!s.listed) return `channel ${s.name} is not live on the server`;
  if (now - s.lastFrameMs >= 1000) return `no frame from ${s.name} for ${((now - s.lastFrameMs) / 1000).toFixed(0)} s`;
  return "";
}

function refresh(): void {
  const now = performance.now();
  for (const s of slots) {
    const live = linkUp && s.listed && now - s.lastFrameMs < 1000;
    s.update(live, why(s, now), s.info ? boatNames.get(s.info.boatId) ?? "" : "", now);
  }
  (waitingBox.querySelector(".why") as HTMLElement).textContent =
    !linkUp ? linkWhy : mode === "group" && groupBoatId < 0 ? `no boat ${target} in the world` : `no ${camera} channel of boat ${target} is live`;
  const p = (xs: number[], q: number) => percentile(xs, q);
  root.dataset.latencyP50 = p(latency, 50).toFixed(1);
  root.dataset.latencyP95 = p(latency, 95).toFixed(1);
  root.dataset.latencyN = String(latency.length);
  root.dataset.inPageP50 = p(inPage, 50).toFixed(1);
  root.dataset.decodeP50 = p(decodes, 50).toFixed(1);
  root.dataset.holdP50 = p(holds, 50).toFixed(1);
  root.dataset.channelLegP50 = p(channelLeg, 50).toFixed(1);
  root.dataset.channelLegP95 = p(channelLeg, 95).toFixed(1);
  root.dataset.relayLegP50 = p(relayLeg, 50).toFixed(1);
  root.dataset.relayLegP95 = p(relayLeg, 95).toFixed(1);
  root.dataset.inPageP95 = p(inPage, 95).toFixed(1);
  root.dataset.spreadP95 = p(spreads, 95).toFixed(1);
  root.dataset.spreadMax = spreads.length ? Math.max(...spreads).toFixed(1) : "NaN";
  root.dataset.spreadN = String(spreads.length);
  if (!statsBox.hidden) {
    const lines = slots.map((s) => `${s.name.padEnd(18)} ${s.root.dataset.fps?.padStart(5)} fps  sim ${s.root.dataset.simTime}  shown ${s.shown}`);
    statsBox.textContent = [
      ...lines,
      `latency State -> shown: p50 ${root.dataset.latencyP50} ms, p95 ${root.dataset.latencyP95} ms (${latency.length}); received -> shown p50 ${root.dataset.inPageP50} ms (decode ${root.dataset.decodeP50}, hold + refresh ${root.dataset.holdP50})`,
      `  of which channel (State built -> frame at the server) p50 ${root.dataset.channelLegP50} ms, relay (server -> page) p50 ${root.dataset.relayLegP50} ms`,
      slots.length > 1 ? `spread between screens: p95 ${root.dataset.spreadP95} ms, max ${root.dataset.spreadMax} ms` : "",
      "s: stats  r: reset stats  i: caption  f: full screen",
    ].filter((x) => x).join("\n");
  }
}
window.setInterval(refresh, 250);
window.setInterval(() => link.send({ case: "listChannels", value: {} }), 1000);

document.addEventListener("keydown", (e) => {
  if (e.key === "s") { statsBox.hidden = !statsBox.hidden; refresh(); }
  else if (e.key === "i") document.body.classList.toggle("no-caption");
  else if (e.key === "r") { latency = []; spreads = []; inPage = []; decodes = []; holds = []; channelLeg = []; relayLeg = []; refresh(); }  // measure afresh (after a warm-up)
  else if (e.key === "f") void document.documentElement.requestFullscreen?.().catch(() => {});
});
document.addEventListener("click", () => void document.documentElement.requestFullscreen?.().catch(() => {}));
if (params.get("caption") === "0") document.body.classList.add("no-caption");

link.start();
