// Boats: a table of every boat's telemetry (speed in knots, heading, rpm,
// throttle, gear, helm, trainee), the selected boat's plots over the recent
// minutes, and the selected boat's actions (follow, reset, remove).
import uPlot from "uplot";
import { Gear, type BoatState } from "../gen/coxswain_pb.ts";
import type { Connection } from "../net/connection.ts";
import type { Store } from "../model/store.ts";
import { kTelemetryMinutes } from "../model/store.ts";
import { button, el, panel } from "./dom.ts";
import type { Feedback } from "./feedback.ts";
import { bearing, boatColour, fmt } from "./format.ts";
import { units } from "./units.ts";

const kGear: Record<number, string> = { [Gear.NEUTRAL]: "N", [Gear.FORWARD]: "F", [Gear.REVERSE]: "R" };

interface PlotDef {
  title: string;
  /// A series on `scale` "right" has its own axis on the right (another unit).
  series: { label: string; key: "speedKn" | "rpm" | "throttlePct" | "helmDeg" | "headingDeg" | "rollDeg" | "pitchDeg"; colour: string; scale?: "right"; digits: number }[];
  /// Units of the left (and right) axis, for the axis labels.
  units: [string] | [string, string];
}

const kPlots: PlotDef[] = [
  { title: "Speed", units: ["kn"], series: [{ label: "speed kn", key: "speedKn", colour: "#4cc9f0", digits: 1 }] },
  { title: "Engine", units: ["rpm"], series: [{ label: "rpm", key: "rpm", colour: "#f77f00", digits: 0 }] },
  { title: "Throttle and helm", units: ["%", "°"], series: [
    { label: "throttle %", key: "throttlePct", colour: "#90be6d", digits: 0 },
    { label: "helm °", key: "helmDeg", colour: "#f94144", scale: "right", digits: 1 }] },
  { title: "Heading", units: ["°"], series: [{ label: "heading °", key: "headingDeg", colour: "#f9c74f", digits: 0 }] },
  { title: "Roll and pitch", units: ["°"], series: [
    { label: "roll °", key: "rollDeg", colour: "#b5179e", digits: 1 },
    { label: "pitch °", key: "pitchDeg", colour: "#43aa8b", digits: 1 }] },
];

/// Axis tick labels as plain numbers (no thousands separator to clip: 4600,
/// not ",600"), with as many decimals as the tick step needs.
function tickValues(_u: uPlot, splits: number[]): string[] {
  const step = splits.length > 1 ? Math.abs(splits[1] - splits[0]) : 1;
  const digits = step >= 1 ? 0 : Math.min(3, Math.ceil(-Math.log10(step)));
  return splits.map((v) => v.toFixed(digits));
}

export class BoatsPanel {
  readonly root: HTMLElement;
  private table: HTMLTableSectionElement;
  private detail: HTMLElement;
  private title: HTMLElement;
  private actions: HTMLElement;
  private messageRow!: HTMLElement;
  private plots: uPlot[] = [];
  private plotBox: HTMLElement;
  private windowSel: HTMLSelectElement;
  private rows = new Map<number, HTMLTableRowElement>();
  private lastPlotMs = 0;
  private speedHead: HTMLElement;
  selected = 0;
  onSelect: (id: number) => void = () => {};
  onFollow: (id: number) => void = () => {};

  constructor(private readonly store: Store, private readonly conn: () => Connection | null, private readonly fb: Feedback) {
    const [p, body] = panel("Boats", "boats");
    this.root = p;
    this.table = el("tbody") as HTMLTableSectionElement;
    this.speedHead = el("th", { "data-testid": "boats-speed-unit" }, units.speed);
    const head = el("thead", {}, el("tr", {}, ...["", "Boat", "Trainee"].map((h) => el("th", {}, h)), this.speedHead,
      ...["Hdg", "rpm", "Thr", "Gear", "Helm"].map((h) => el("th", {}, h))));
    units.onChange(() => { this.speedHead.textContent = units.speed; });
    body.append(el("table", { class: "boats", "data-testid": "boats-table" }, head, this.table));
    this.title = el("h3", { "data-testid": "boat-detail-title" }, "Select a boat");
    this.windowSel = el("select", { title: "How much history the plots show" },
      ...[1, 2, 5, 10].map((m) => el("option", { value: String(m), selected: m === 5 }, `${m} min`))) as HTMLSelectElement;
    this.windowSel.onchange = () => this.redrawPlots(true);
    const status = el("span", { class: "status" });
    this.actions = el("div", { class: "actions boat-actions" },
      button("Follow on map", "Keep this boat centred on the map", "boat-follow", () => this.onFollow(this.selected)),
      button("Reset to spawn", "Put the boat back at its spawn pose, at rest", "boat-reset", () => {
        const c = this.conn();
        if (c && this.selected) void this.fb.run(c, "boat reset", status, (cc) => cc.command({ case: "resetBoat", value: { boatId: this.selected } }));
      }),
      button("Remove", "Take the boat out of the exercise", "boat-remove", () => {
        const c = this.conn();
        const b = this.store.boat(this.selected);
        if (!c || !b || !window.confirm(`Remove boat ${b.name} from the exercise?`)) return;
        void this.fb.run(c, "remove boat", status, (cc) => cc.command({ case: "removeBoat", value: { boatId: this.selected } }));
      }),
      status);
    // A text to the trainee at this boat's helm (coxswain-helm prints it).
    const text = el("input", { type: "text", maxlength: 500, placeholder: "message to the helm…", "data-testid": "helm-message",
                               title: "A text message to the trainee at this boat's helm" }) as HTMLInputElement;
    const sendText = () => {
      const c = this.conn();
      const t = text.value.trim();
      if (!c || !this.selected || !t) return;
      void this.fb.run(c, "message to helm", status, (cc) => cc.command({ case: "sendText", value: { boatId: this.selected, text: t } }))
        .then((o) => { if (o.ok) text.value = ""; });
    };
    text.onkeydown = (e) => { if (e.key === "Enter") { e.preventDefault(); sendText(); } };
    this.messageRow = el("div", { class: "actions boat-message" }, text,
      button("Send", "Send the message to this boat's helm", "helm-message-send", sendText));
    this.plotBox = el("div", { class: "plots", "data-testid": "boat-plots" });
    this.detail = el("div", { class: "boat-detail" }, el("div", { class: "detail-head" }, this.title,
      el("label", {}, "Plots ", this.windowSel)), this.actions, this.messageRow, this.plotBox);
    body.append(this.detail);
  }

  setEnabled(on: boolean): void {
    for (const b of this.actions.querySelectorAll("button")) {
      if (b.dataset.testid !== "boat-follow") (b as HTMLButtonElement).disabled = !on;
    }
    for (const x of this.messageRow.querySelectorAll("button, input")) (x as HTMLInputElement).disabled = !on;
  }

  select(id: number): void {
    this.selected = id;
    this.redrawPlots(true);
  }

  update(boats: BoatState[]): void {
    const seen = new Set<number>();
    for (const b of boats) {
      seen.add(b.id);
      let tr = this.rows.get(b.id);
      if (!tr) {
        tr = el("tr", { "data-boat-id": b.id }) as HTMLTableRowElement;
        tr.onclick = () => this.onSelect(b.id);
        this.rows.set(b.id, tr);
        this.table.append(tr);
      }
      const cells = [
        el("span", { class: "swatch", style: `background:${boatColour(b.name, 1)}` }),
        b.name, b.owner ? (b.ownerConnected ? b.owner : `${b.owner} (left)`) : "—", fmt(units.fromKn(b.speedKn), 1), bearing(b.headingDeg), fmt(b.engineRpm, 0),
        `${fmt(b.throttle * 100, 0)}%`, kGear[b.gear] ?? "?", `${fmt(b.helmDeg, 0)}°`,
      ];
      if (tr.childElementCount !== cells.length) tr.replaceChildren(...cells.map(() => el("td")));
      cells.forEach((c, i) => {
        const td = tr!.children[i] as HTMLElement;
        if (typeof c === "string") {
          if (td.textContent !== c) td.textContent = c;
        } else if (!td.firstChild) {
          td.append(c);
        }
      });
      tr.classList.toggle("selected", b.id === this.selected);
    }
    for (const [id, tr] of this.rows) {
      if (!seen.has(id)) { tr.remove(); this.rows.delete(id); }
    }
    const sel = boats.find((b) => b.id === this.selected);
    this.title.textContent = sel ? `${sel.name} — ${sel.owner ? (sel.ownerConnected ? `driven by ${sel.owner}` : `${sel.owner}'s helm left; the boat waits for them`) : "no trainee"}` +
      (sel.resets ? ` · ${sel.resets} numerical resets` : "") : "Select a boat";
    if (performance.now() - this.lastPlotMs > 500) this.redrawPlots(false);
  }

  private redrawPlots(rebuild: boolean): void {
    this.lastPlotMs = performance.now();
    const tel = this.store.telemetry.get(this.selected);
    if (!tel) {
      for (const p of this.plots) p.destroy();
      this.plots = [];
      this.plotBox.replaceChildren(el("p", { class: "hint" }, "Click a boat on the map or in the table."));
      return;
    }
    const minutes = Math.min(kTelemetryMinutes, Number(this.windowSel.value));
    const tEnd = tel.t.length ? tel.t[tel.t.length - 1] : 0;
    let i0 = 0;
    while (i0 < tel.t.length && tel.t[i0] < tEnd - minutes * 60) i0++;
    const t = tel.t.slice(i0);
    // How many samples the plots draw (for tests and tools; the plots show them).
    if (this.plotBox.dataset.samples !== String(t.length)) this.plotBox.dataset.samples = String(t.length);
    // Two plots a row (.plots is a two-column grid with a 6 px gap).
    const width = Math.max(220, Math.floor((this.plotBox.clientWidth - 6) / 2));
    if (rebuild || this.plots.length !== kPlots.length || this.plotBox.dataset.width !== String(width)) {
      for (const p of this.plots) p.destroy();
      this.plots = [];
      this.plotBox.replaceChildren();
      this.plotBox.dataset.width = String(width);
      for (const def of kPlots) {
        const axis = (side: 1 | 3, unit: string, scale: string): uPlot.Axis => ({
          stroke: "#9fb3c8", grid: { show: side === 3, stroke: "rgba(255,255,255,0.06)" }, side, scale,
          label: unit, labelSize: 16, space: 16, values: tickValues,
          // Wide enough for the longest tick label (never clipped: "4600", "758.80").
          size: (_u: uPlot, values: string[] | null) =>
            Math.ceil(14 + 6.6 * Math.max(3, ...(values ?? []).map((v) => v.length))),
        });
        const opts: uPlot.Options = {
          title: def.title,
          width,
          height: 150,
          legend: { show: true, live: true },
          cursor: { drag: { x: false, y: false } },
          scales: { x: { time: false }, y: {}, ...(def.units.length > 1 ? { right: {} } : {}) },
          axes: [
            { stroke: "#9fb3c8", grid: { stroke: "rgba(255,255,255,0.06)" }, label: "sim time [s]", labelSize: 14, size: 30, values: tickValues },
            axis(3, def.units[0], "y"),
            ...(def.units.length > 1 ? [axis(1, def.units[1]!, "right")] : []),
          ],
          series: [{ label: "t" }, ...def.series.map((s) => ({
            label: s.label, stroke: s.colour, width: 1.5, scale: s.scale ?? "y",
            value: (_u: uPlot, v: number | null) => (v === null || v === undefined ? "—" : v.toFixed(s.digits)),
          }))],
        };
        const data: uPlot.AlignedData = [t, ...def.series.map((s) => series(tel[s.key].slice(i0), s.key))];
        const div = el("div", { class: "plot" });
        this.plotBox.append(div);
        const u = new uPlot(opts, data, div);
        this.plots.push(u);
        showLatest(u, div);
      }
      return;
    }
    kPlots.forEach((def, k) => {
      this.plots[k].setData([t, ...def.series.map((s) => series(tel[s.key].slice(i0), s.key))]);
      showLatest(this.plots[k], this.plotBox.children[k] as HTMLElement);
    });
  }
}

/// The legend shows the newest values while the pointer is not over the plot
/// (uPlot shows "--" then).
function showLatest(u: uPlot, div: HTMLElement): void {
  if (div.matches(":hover")) return;
  const n = u.data[0].length;
  if (n > 0) u.setLegend({ idx: n - 1 }, false);
}

/// A plot's values; the heading line breaks where it wraps through north
/// instead of drawing a spike across the plot.
function series(v: number[], key: string): (number | null)[] {
  if (key !== "headingDeg") return v;
  return v.map((x, i) => (i > 0 && Math.abs(x - v[i - 1]) > 180 ? null : x));
}
