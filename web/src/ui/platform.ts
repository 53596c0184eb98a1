// The motion platform of the selected boat: the commanded pose relative to
// neutral, the felt specific force, the six actuator lengths as bars between
// their stroke limits (amber in the last 10 % of the stroke), and the
// saturation flags decoded (server/motion/saturation.h).
import type { BoatState } from "../gen/coxswain_pb.ts";
import { el, panel } from "./dom.ts";
import { fmt } from "./format.ts";

const kFlags = ["input invalid", "input clipped", "tilt rate", "tilt limit", "excursion", "workspace",
                "velocity", "acceleration", "washout reset", "stroke brake", "stroke step"];

export class PlatformPanel {
  readonly root: HTMLElement;
  private body: HTMLElement;
  private pose: HTMLElement;
  private bars: { fill: HTMLElement; value: HTMLElement; bar: HTMLElement }[] = [];
  private flags: HTMLElement;
  private head: HTMLElement;

  constructor() {
    const [p, body] = panel("Motion platform", "platform");
    this.root = p;
    this.body = body;
    this.head = el("p", { class: "hint", "data-testid": "platform-head" }, "Select a boat with a platform.");
    this.pose = el("div", { class: "pose", "data-testid": "platform-pose" });
    const barsBox = el("div", { class: "actuators", "data-testid": "platform-actuators" });
    for (let i = 0; i < 6; i++) {
      const fill = el("div", { class: "fill" });
      const value = el("div", { class: "value" }, "—");
      const bar = el("div", { class: "bar", "data-testid": `actuator-${i + 1}` }, fill);
      barsBox.append(el("div", { class: "actuator" }, value, bar, el("div", { class: "name" }, `L${i + 1}`)));
      this.bars.push({ fill, value, bar });
    }
    this.flags = el("div", { class: "flags", "data-testid": "platform-flags" });
    this.body.append(this.head, this.pose, barsBox, this.flags);
  }

  update(b: BoatState | undefined): void {
    const p = b?.platform;
    if (!b || !p) {
      this.head.textContent = b ? `${b.name} has no motion platform assigned.` : "Select a boat with a platform.";
      this.root.classList.add("empty");
      return;
    }
    this.root.classList.remove("empty");
    const scaled = p.strokeFraction < 0.999 ? `cue scaled to ${fmt(p.strokeFraction * 100, 0)} % to fit the stroke` : "cue not scaled";
    this.head.textContent = `${p.name} (id ${p.platformId}) on ${b.name} · ${scaled}`;
    const f = p.feltSpecificForceMps2;
    const rows: [string, string][] = [
      ["surge", `${fmt(p.xM * 1000, 1)} mm`], ["sway", `${fmt(p.yM * 1000, 1)} mm`], ["heave", `${fmt(p.zM * 1000, 1)} mm`],
      ["roll", `${fmt(p.rollDeg, 2)}°`], ["pitch", `${fmt(p.pitchDeg, 2)}°`], ["yaw", `${fmt(p.yawDeg, 2)}°`],
      ["felt force", f ? `${fmt(f.x, 2)}, ${fmt(f.y, 2)}, ${fmt(f.z, 2)} m/s²` : "—"],
    ];
    this.pose.replaceChildren(...rows.map(([k, v]) => el("div", { class: "kv" }, el("span", {}, k), el("b", {}, v))));
    const lo = p.minLengthM, hi = p.maxLengthM;
    this.bars.forEach((bar, i) => {
      const l = p.lengthsM[i];
      if (l === undefined || !(hi > lo)) return;
      const frac = Math.min(1, Math.max(0, (l - lo) / (hi - lo)));
      bar.fill.style.height = `${(frac * 100).toFixed(1)}%`;
      bar.bar.classList.toggle("near-limit", frac < 0.1 || frac > 0.9);
      bar.bar.title = `L${i + 1} ${fmt(l, 4)} m, stroke ${fmt(lo, 3)}..${fmt(hi, 3)} m`;
      bar.bar.dataset.fraction = frac.toFixed(3);
      bar.value.textContent = `${fmt(l * 1000, 0)}`;
    });
    const on = kFlags.filter((_, i) => (p.flags >> i) & 1);
    this.flags.textContent = on.length ? `limits: ${on.join(", ")}` : "within limits";
    this.flags.classList.toggle("warn", on.length > 0);
  }
}
