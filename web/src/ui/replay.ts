// Replay (docs/replay.md): the bar above the map while the server replays a
// recording through the live stream. A timeline of the recording with its
// events as markers (click the line to seek to a sim time, a marker to seek
// to that event), play/pause, one State back or forward, speed 0.25–16×,
// stop (back to the held live world) and take over (live training from the
// paused point, recorded to a new file). Map, plots and video need nothing
// of their own: the replayed States are States, so they follow.
import type { MessageInitShape } from "@bufbuild/protobuf";
import type { ReplayInfo, ReplayMark, ReplaySchema, State } from "../gen/coxswain_pb.ts";
import type { Connection } from "../net/connection.ts";
import { button, el } from "./dom.ts";
import type { Feedback } from "./feedback.ts";
import { clock } from "./format.ts";

type ReplayAction = NonNullable<MessageInitShape<typeof ReplaySchema>["action"]>;
const kSpeeds = [0.25, 0.5, 1, 2, 4, 8, 16];

export class ReplayBar {
  readonly root: HTMLElement;
  private title: HTMLElement;
  private position: HTMLElement;
  private status: HTMLElement;
  private timeline: HTMLElement;
  private cursor: HTMLElement;
  private markers: HTMLElement;
  private playBtn: HTMLButtonElement;
  private speed: HTMLSelectElement;
  private controls: HTMLButtonElement[] = [];
  private info: ReplayInfo | null = null;
  private marks: ReplayMark[] = [];
  private marksKey = "";
  private canChange = false;

  constructor(private readonly conn: () => Connection | null, private readonly fb: Feedback) {
    this.title = el("span", { class: "replay-title", "data-testid": "replay-title" });
    this.position = el("span", { class: "replay-pos", "data-testid": "replay-position" });
    this.status = el("span", { class: "status", "data-testid": "replay-status" });
    this.playBtn = button("▶", "Play / pause the replay", "replay-play", () => {
      this.send(this.info?.playing ? "pause" : "play", this.info?.playing ? { case: "pause", value: {} } : { case: "play", value: {} });
    });
    const back = button("◀ 1", "One State back (pauses)", "replay-back", () => this.send("step back", { case: "step", value: -1 }));
    const fwd = button("1 ▶", "One State forward (pauses)", "replay-step", () => this.send("step", { case: "step", value: 1 }));
    this.speed = el("select", { "data-testid": "replay-speed", title: "Replay speed" }) as HTMLSelectElement;
    for (const s of kSpeeds) this.speed.append(el("option", { value: String(s) }, `${s}×`));
    this.speed.value = "1";
    this.speed.onchange = () => this.send(`speed ${this.speed.value}×`, { case: "speed", value: Number(this.speed.value) });
    const stop = button("■ Stop", "End the replay: back to the live world exactly as it was held", "replay-stop",
      () => this.send("stop replay", { case: "stop", value: {} }));
    const take = button("Take over here", "Resume LIVE training from this paused moment (boats, engines, wind, traffic as recorded); recorded to a new file", "replay-takeover",
      () => this.send("take over", { case: "takeOver", value: { name: "" } }));
    this.controls = [this.playBtn, back, fwd, stop, take];
    this.cursor = el("div", { class: "replay-cursor" });
    this.markers = el("div", { class: "replay-markers" });
    this.timeline = el("div", { class: "replay-timeline", "data-testid": "replay-timeline", title: "Click to seek" },
      this.markers, this.cursor);
    this.timeline.onclick = (e) => {
      if (!this.info || !this.canChange || (e.target as HTMLElement).classList.contains("replay-mark")) return;
      const r = this.timeline.getBoundingClientRect();
      const u = Math.min(1, Math.max(0, (e.clientX - r.left) / r.width));
      const t = this.info.startS + u * (this.info.endS - this.info.startS);
      this.send(`seek ${clock(t)}`, { case: "seekS", value: t });
    };
    this.root = el("div", { class: "replay-bar", "data-testid": "replay-bar", hidden: true },
      el("div", { class: "replay-row" }, this.title, this.playBtn, back, fwd, this.speed, this.position, stop, take, this.status),
      this.timeline);
  }

  /// Starts replaying a recording of the server's folder (the recordings panel's button).
  start(name: string): void {
    this.send(`replay ${name}`, { case: "start", value: { name, speed: 1, paused: false } });
  }

  setEnabled(on: boolean): void {
    this.canChange = on;
    for (const b of this.controls) b.disabled = !on;
    this.speed.disabled = !on;
  }

  update(s: State): void {
    const r = s.replay;
    this.root.hidden = !r;
    this.info = r ?? null;
    if (!r) return;
    this.title.textContent = `REPLAY ${r.name}`;
    this.title.title = r.problem || `${r.states} States`;
    this.playBtn.textContent = r.playing ? "❚❚" : "▶";
    this.position.textContent = `${clock(r.positionS)} / ${clock(r.endS)} (${r.stateIndex + 1}/${r.states})`;
    if (document.activeElement !== this.speed) this.speed.value = String(r.speed);
    const span = Math.max(1e-9, r.endS - r.startS);
    this.cursor.style.left = `${(100 * (r.positionS - r.startS)) / span}%`;
    // The marks come once a second; redraw them only when they change.
    if (r.marks.length) {
      const key = `${r.name}/${r.marksRevision}`;
      if (key !== this.marksKey) {
        this.marksKey = key;
        this.marks = r.marks;
        this.markers.replaceChildren(...this.marks.map((m, i) => {
          const d = el("div", { class: "replay-mark", "data-testid": "replay-mark", "data-what": m.what,
                                title: `${clock(m.simTimeS)} ${m.what}: ${m.newValue} (${m.who})` });
          d.style.left = `${(100 * (m.simTimeS - r.startS)) / span}%`;
          d.onclick = () => { if (this.canChange) this.send(`seek to ${m.what}`, { case: "seekEvent", value: i }); };
          return d;
        }));
      }
    }
  }

  private send(what: string, action: ReplayAction): void {
    const c = this.conn();
    if (!c) return;
    void this.fb.run(c, what, this.status, (cc) => cc.command({ case: "replay", value: { action } }));
  }
}
