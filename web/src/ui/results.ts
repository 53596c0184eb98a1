// Trainee results that last (docs/exercise.md "Results"): the server's
// stored drill results (ListResults, refreshed every 5 s), either a
// trainee's history — a table, newest first, and a trend plot of the score —
// or the leaderboard per drill (each trainee's best). CSV export of what is
// shown. Hidden until the scenario has drills or the server has results.
import uPlot from "uplot";
import type { Course, DrillResult, ResultList } from "../gen/coxswain_pb.ts";
import { DrillStatus } from "../gen/coxswain_pb.ts";
import type { Connection } from "../net/connection.ts";
import { button, el, panel } from "./dom.ts";
import { clock, fmt } from "./format.ts";

const kStatus: Record<DrillStatus, string> = {
  [DrillStatus.DRILL_READY]: "ready",
  [DrillStatus.DRILL_RUNNING]: "running",
  [DrillStatus.DRILL_FINISHED]: "finished",
  [DrillStatus.DRILL_TIMED_OUT]: "timed out",
  [DrillStatus.DRILL_STOPPED]: "stopped",
};

const kCsvColumns = ["id", "finished", "trainee", "boat", "boat_type", "scenario", "drill", "attempt", "status",
                     "total_pct", "elapsed_s", "gates_passed", "gates_missed", "wrong_way", "buoy_contacts",
                     "boat_contacts", "corridor_exits", "speed_rms_kn", "recording"];

/// One CSV field: quoted when it holds a comma, quote or line break.
function csvField(v: string | number): string {
  const s = String(v);
  return /[",\n\r]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

export function resultsCsv(results: DrillResult[]): string {
  const lines = [kCsvColumns.join(",")];
  for (const r of results) {
    const s = r.score;
    lines.push([r.id.toString(), r.finished, r.trainee, r.boat, r.boatType, r.scenario, r.drill, r.attempt,
      kStatus[r.status], fmt(r.totalPct, 2), fmt(r.elapsedS, 2), s?.gatesPassed ?? 0, s?.gatesMissed ?? 0,
      s?.wrongWay ?? 0, s?.buoyContacts ?? 0, s?.boatContacts ?? 0, s?.corridorExits ?? 0,
      fmt(s?.speedRmsKn ?? 0, 2), r.recording].map(csvField).join(","));
  }
  return lines.join("\n") + "\n";
}

export class ResultsPanel {
  readonly root: HTMLElement;
  private trainee: HTMLInputElement;
  private drill: HTMLSelectElement;
  private mode: HTMLSelectElement;
  private where: HTMLElement;
  private table: HTMLTableSectionElement;
  private csv: HTMLAnchorElement;
  private plotBox: HTMLElement;
  private plot: uPlot | null = null;
  private hasDrills = false;
  private hasResults = false;

  constructor(private readonly conn: () => Connection | null) {
    const [p, body] = panel("Trainee results", "results");
    this.root = p;
    this.trainee = el("input", { type: "text", placeholder: "trainee (empty = everyone)", "data-testid": "results-trainee" }) as HTMLInputElement;
    this.drill = el("select", { "data-testid": "results-drill" }, el("option", { value: "" }, "every drill")) as HTMLSelectElement;
    this.mode = el("select", { "data-testid": "results-mode" },
      el("option", { value: "history" }, "history"), el("option", { value: "leaderboard" }, "leaderboard")) as HTMLSelectElement;
    this.where = el("p", { class: "hint", "data-testid": "results-store" });
    this.csv = el("a", { class: "button", download: "coxswain-results.csv", "data-testid": "results-csv",
                         title: "The results shown, as CSV" }, "Export CSV") as HTMLAnchorElement;
    for (const c of [this.trainee, this.drill, this.mode]) c.onchange = () => this.refresh();
    this.table = el("tbody") as HTMLTableSectionElement;
    this.plotBox = el("div", { class: "results-plot", "data-testid": "results-trend" });
    body.append(
      el("div", { class: "actions" }, this.trainee, this.drill, this.mode,
        button("Refresh", "Ask the server again", "results-refresh", () => this.refresh()), this.csv),
      el("table", { class: "scoreboard results", "data-testid": "results-table" },
        el("thead", {}, el("tr", {}, ...["When (UTC)", "Trainee", "Boat", "Drill", "Status", "Score", "Time", "Gates",
                                         "Contacts", "Recording"].map((h) => el("th", {}, h)))), this.table),
      this.plotBox, this.where);
    window.setInterval(() => this.refresh(), 5000);
  }

  refresh(): void {
    this.conn()?.send({ case: "listResults", value: {
      trainee: this.trainee.value.trim(), drill: this.drill.value, leaderboard: this.mode.value === "leaderboard", limit: 0,
    } });
  }

  /// The drill picker follows the scenario's drills (results of other drills stay reachable by "every drill").
  update(course: Course | null): void {
    // Shown with a scenario that has drills, or once there are results to see.
    this.hasDrills = !!course?.drills.length;
    this.root.hidden = !this.hasDrills && !this.hasResults;
    const names = (course?.drills ?? []).map((d) => d.name);
    const key = names.join("\n");
    if (this.drill.dataset.names === key) return;
    const keep = this.drill.value;
    this.drill.dataset.names = key;
    this.drill.replaceChildren(el("option", { value: "" }, "every drill"), ...names.map((n) => el("option", { value: n }, n)));
    if (names.includes(keep)) this.drill.value = keep;
  }

  onList(l: ResultList): void {
    if (l.results.length) this.hasResults = true;
    this.root.hidden = !this.hasDrills && !this.hasResults;
    this.where.textContent = l.problem ? `The results cannot be read: ${l.problem}` : `Stored in ${l.store || "nowhere"}.`;
    this.where.className = l.problem ? "hint problem" : "hint";
    this.table.replaceChildren(...l.results.map((r) => el("tr", { class: "result-row", "data-trainee": r.trainee,
                                                                  "data-drill": r.drill, "data-score": fmt(r.totalPct, 1) },
      el("td", {}, r.finished.replace("T", " ").replace(/\.\d+Z$/, "")),
      el("td", {}, r.trainee || "—"),
      el("td", { title: r.boatType }, r.boat),
      el("td", {}, r.attempt > 1 ? `${r.drill} #${r.attempt}` : r.drill),
      el("td", {}, kStatus[r.status]),
      el("td", { class: "total" }, `${fmt(r.totalPct, 1)} %`),
      el("td", {}, clock(r.elapsedS)),
      el("td", {}, `${r.score?.gatesPassed ?? 0}/${r.score?.gates.length ?? 0}`),
      el("td", {}, `${r.score?.buoyContacts ?? 0} buoy · ${r.score?.boatContacts ?? 0} boat`),
      el("td", {}, r.recording || "—"))));
    if (!l.results.length) this.table.append(el("tr", {}, el("td", { colspan: 10, class: "hint" }, "No results yet.")));
    this.csv.href = `data:text/csv;charset=utf-8,${encodeURIComponent(resultsCsv(l.results))}`;
    this.drawTrend(l);
  }

  /// History only: the score of each run, oldest first.
  private drawTrend(l: ResultList): void {
    const runs = l.query?.leaderboard ? [] : [...l.results].reverse();
    this.plotBox.hidden = runs.length < 2;
    this.plotBox.dataset.points = String(runs.length);
    if (runs.length < 2) return;
    const data: uPlot.AlignedData = [runs.map((_, i) => i + 1), runs.map((r) => r.totalPct)];
    if (!this.plot) {
      this.plot = new uPlot({
        title: "Score per run [%]", width: Math.max(300, this.root.clientWidth - 24), height: 140,
        scales: { x: { time: false }, y: { range: [0, 100] } },
        series: [{ label: "run" }, { label: "score %", stroke: "#4cc9f0", points: { show: true } }],
      }, data, this.plotBox);
    } else {
      this.plot.setData(data);
    }
  }
}
