// The scoreboard: every boat's latest run of each drill, live from
// State.scoreboard (docs/exercise.md): status, gates passed of all, the
// penalties counted so far and the total (100 % − Σ weight × penalty). A row
// opens its breakdown, the terms of that sum. The instructor starts a drill
// of the scenario's exercise for one boat or all, and stops it. Hidden while
// the scenario has no drills.
import type { Course, DrillScore, State } from "../gen/coxswain_pb.ts";
import { DrillStatus } from "../gen/coxswain_pb.ts";
import type { Connection } from "../net/connection.ts";
import { button, el, panel } from "./dom.ts";
import type { Feedback } from "./feedback.ts";
import { clock, fmt } from "./format.ts";

const kStatus: Record<DrillStatus, string> = {
  [DrillStatus.DRILL_READY]: "ready",
  [DrillStatus.DRILL_RUNNING]: "running",
  [DrillStatus.DRILL_FINISHED]: "finished",
  [DrillStatus.DRILL_TIMED_OUT]: "timed out",
  [DrillStatus.DRILL_STOPPED]: "stopped",
};

export class ScoreboardPanel {
  readonly root: HTMLElement;
  private drill: HTMLSelectElement;
  private boat: HTMLSelectElement;
  private startBtn: HTMLButtonElement;
  private stopBtn: HTMLButtonElement;
  private status: HTMLElement;
  private table: HTMLTableSectionElement;
  private detail: HTMLElement;
  private open = "";  // key of the row whose breakdown is shown
  private readonly rows = new Map<string, HTMLElement>();  // by run key, the rows shown
  private canChange = false;

  constructor(private readonly conn: () => Connection | null, private readonly fb: Feedback) {
    const [p, body] = panel("Scoreboard", "scoreboard");
    this.root = p;
    this.drill = el("select", { "data-testid": "drill-select", title: "A drill of the scenario's exercise" }) as HTMLSelectElement;
    this.boat = el("select", { "data-testid": "drill-boat", title: "Which boat runs it" }) as HTMLSelectElement;
    this.status = el("span", { class: "status", "data-testid": "drill-status" });
    this.startBtn = button("▶ Start drill", "Make the boat ready: its clock starts at the first gate", "drill-start", () => {
      const c = this.conn();
      if (!c || !this.drill.value) return;
      const ids = this.boat.value === "0" ? [] : [Number(this.boat.value)];
      void this.fb.run(c, `start ${this.drill.value}`, this.status,
        (cc) => cc.command({ case: "startDrill", value: { drill: this.drill.value, boatIds: ids } }));
    });
    this.stopBtn = button("■ Stop", "End the drill now: the gates left are missed", "drill-stop", () => {
      const c = this.conn();
      if (!c) return;
      const ids = this.boat.value === "0" ? [] : [Number(this.boat.value)];
      void this.fb.run(c, "stop drill", this.status, (cc) => cc.command({ case: "stopDrill", value: { boatIds: ids } }));
    });
    this.table = el("tbody") as HTMLTableSectionElement;
    // On the body, not the rows: the rows are rebuilt ten times a second.
    this.table.onclick = (e) => {
      const tr = (e.target as HTMLElement).closest("tr");
      if (!tr?.dataset.key) return;
      this.open = this.open === tr.dataset.key ? "" : tr.dataset.key;
      this.detail.hidden = !this.open;
    };
    this.detail = el("div", { class: "score-detail", "data-testid": "score-detail", hidden: true });
    const heads = ["Boat", "Trainee", "Drill", "Status", "Gates", "Missed", "Wrong way", "Contacts", "Exits", "Time",
                   "Speed RMS", "Reversals", "Score"];
    body.append(
      el("div", { class: "actions" }, el("label", {}, "Drill ", this.drill), el("label", {}, "Boat ", this.boat)),
      el("div", { class: "actions" }, this.startBtn, this.stopBtn, this.status),
      el("table", { class: "scoreboard", "data-testid": "scoreboard-table" },
        el("thead", {}, el("tr", {}, ...heads.map((h) => el("th", {}, h)))), this.table),
      this.detail);
  }

  setEnabled(on: boolean): void {
    this.canChange = on;
    this.drill.disabled = this.boat.disabled = this.startBtn.disabled = this.stopBtn.disabled = !on;
  }

  update(s: State, course: Course | null): void {
    // Only for a scenario with drills (or runs on the board): otherwise the map keeps the room.
    this.root.hidden = !(course?.drills.length || s.scoreboard.length);
    if (this.root.hidden) return;
    this.syncOptions(s, course);
    // Rows are kept and updated in place: a row rebuilt at every update
    // would slip from under the pointer between press and release.
    const rows = s.scoreboard.map((d) => this.keep(this.row(d)));
    if (!rows.length) {
      rows.push(el("tr", {}, el("td", { colspan: 13, class: "hint" },
        course?.drills.length ? "No drill run yet: pick a drill and a boat, then Start." : "This scenario has no drills.")));
    }
    const same = rows.length === this.table.children.length && rows.every((r, i) => this.table.children[i] === r);
    if (!same) this.table.replaceChildren(...rows);
    for (const k of [...this.rows.keys()]) {
      if (!s.scoreboard.some((d) => key(d) === k)) this.rows.delete(k);
    }
    const open = s.scoreboard.find((d) => key(d) === this.open);
    this.detail.hidden = !open;
    if (open) this.showDetail(open);
  }

  /// The row already shown for this run, brought up to date from `fresh`
  /// (or `fresh` itself for a new run).
  private keep(fresh: HTMLElement): HTMLElement {
    const k = fresh.dataset.key ?? "";
    const old = this.rows.get(k);
    if (!old) {
      this.rows.set(k, fresh);
      return fresh;
    }
    if (old.outerHTML !== fresh.outerHTML) {
      for (const a of [...old.attributes]) if (!fresh.hasAttribute(a.name)) old.removeAttribute(a.name);
      for (const a of [...fresh.attributes]) old.setAttribute(a.name, a.value);
      old.replaceChildren(...fresh.childNodes);
    }
    return old;
  }

  private row(d: DrillScore): HTMLElement {
    const tr = el("tr", { class: `drill-row ${kStatus[d.status].replace(" ", "-")}${key(d) === this.open ? " open" : ""}`,
                          "data-boat": d.boatName, "data-drill": d.drill, "data-status": kStatus[d.status],
                          "data-score": fmt(d.totalPct, 1), title: "Show the breakdown of the score" },
      el("td", {}, d.boatName),
      el("td", {}, d.trainee || "—"),
      el("td", {}, d.attempt > 1 ? `${d.drill} #${d.attempt}` : d.drill),
      el("td", { class: "drill-state" }, kStatus[d.status]),
      el("td", { "data-testid": "gates-passed" }, `${d.gatesPassed}/${d.gates.length}`),
      el("td", {}, d.gatesMissed),
      el("td", {}, d.wrongWay),
      el("td", {}, `${d.buoyContacts} buoy · ${d.boatContacts} boat`),
      el("td", {}, d.corridorExits),
      el("td", {}, clock(d.elapsedS)),
      el("td", {}, `${fmt(d.speedRmsKn, 1)} kn`),
      el("td", {}, d.throttleReversals + d.helmReversals),
      el("td", { class: "total", "data-testid": "drill-total" }, `${fmt(d.totalPct, 1)} %`));
    tr.dataset.key = key(d);
    return tr;
  }

  private showDetail(d: DrillScore): void {
    this.detail.replaceChildren(
      el("h3", {}, `${d.boatName} · ${d.drill}: ${fmt(d.totalPct, 1)} %`),
      el("table", { class: "breakdown" },
        el("thead", {}, el("tr", {}, ...["Penalty", "Amount", "Weight", "Points off"].map((h) => el("th", {}, h)))),
        el("tbody", {}, ...d.breakdown.map((l) => el("tr", { class: l.points > 0 ? "hit" : "" },
          el("td", {}, l.what), el("td", {}, fmt(l.amount, 2)), el("td", {}, fmt(l.weight, 2)),
          el("td", {}, fmt(l.points, 1)))))));
  }

  private syncOptions(s: State, course: Course | null): void {
    const drills = (course?.drills ?? []).map((d) => d.name);
    const dk = drills.join("\n");
    if (this.drill.dataset.names !== dk) {
      const keep = this.drill.value;
      this.drill.dataset.names = dk;
      this.drill.replaceChildren(...drills.map((n, i) => el("option", { value: n, title: course!.drills[i].description }, n)));
      if (drills.includes(keep)) this.drill.value = keep;
    }
    const bk = s.boats.map((b) => `${b.id}:${b.name}`).join("\n");
    if (this.boat.dataset.ids !== bk) {
      const keep = this.boat.value;
      this.boat.dataset.ids = bk;
      this.boat.replaceChildren(el("option", { value: "0" }, "every boat"),
        ...s.boats.map((b) => el("option", { value: String(b.id) }, b.name)));
      if ([...this.boat.options].some((o) => o.value === keep)) this.boat.value = keep;
    }
    const none = !drills.length;
    this.startBtn.disabled = !this.canChange || none;
    this.stopBtn.disabled = !this.canChange || !s.scoreboard.some(
      (d) => d.status === DrillStatus.DRILL_READY || d.status === DrillStatus.DRILL_RUNNING);
  }
}

function key(d: DrillScore): string {
  return `${d.boatId}/${d.drill}`;
}
