// Recording: start (with an optional name) and stop the exercise recording
// on the server, a REC indicator while it runs, and the recordings in the
// server's folder (ListRecordings, refreshed every 5 s and after a change):
// name, start, sim duration, size, boats, and whether it ended cleanly.
import type { RecordingInfo, RecordingList, State } from "../gen/coxswain_pb.ts";
import type { Connection } from "../net/connection.ts";
import { button, el, panel } from "./dom.ts";
import type { Feedback } from "./feedback.ts";
import { bytes, clock } from "./format.ts";

export class RecordingsPanel {
  readonly root: HTMLElement;
  readonly indicator: HTMLElement;
  /// Where other views add themselves under the list (the debrief form).
  readonly body: HTMLElement;
  private name: HTMLInputElement;
  private startBtn: HTMLButtonElement;
  private stopBtn: HTMLButtonElement;
  private status: HTMLElement;
  private table: HTMLTableSectionElement;
  private active = "";
  private canChange = false;
  /// Buttons for a row (Replay, Video…), added by their own modules.
  readonly rowActions: ((r: RecordingInfo, enabled: boolean) => HTMLElement)[] = [];

  constructor(private readonly conn: () => Connection | null, private readonly fb: Feedback) {
    const [p, body] = panel("Recordings", "recordings");
    this.root = p;
    this.body = body;
    this.indicator = el("span", { class: "rec", "data-testid": "rec-indicator", hidden: true }, "● REC");
    this.name = el("input", { type: "text", placeholder: "name (empty = date + scenario)", "data-testid": "record-name",
                              title: "Letters, digits, . _ - ; .coxrec is appended" }) as HTMLInputElement;
    this.status = el("span", { class: "status", "data-testid": "record-status" });
    this.startBtn = button("● Start recording", "Record every State and event of the exercise on the server", "record-start", () => {
      const c = this.conn();
      if (!c) return;
      void this.fb.run(c, "start recording", this.status, (cc) => cc.command({ case: "startRecording", value: { name: this.name.value.trim() } }))
        .then(() => this.refresh());
    });
    this.stopBtn = button("■ Stop", "Close the recording file", "record-stop", () => {
      const c = this.conn();
      if (!c) return;
      void this.fb.run(c, "stop recording", this.status, (cc) => cc.command({ case: "stopRecording", value: {} }))
        .then(() => this.refresh());
    });
    this.table = el("tbody") as HTMLTableSectionElement;
    body.append(
      el("div", { class: "actions" }, this.name),
      el("div", { class: "actions" }, this.startBtn, this.stopBtn, this.status),
      el("table", { class: "recordings", "data-testid": "recordings-table" },
        el("thead", {}, el("tr", {}, ...["Name", "Sim time", "Size", "Boats", "", ""].map((h) => el("th", {}, h)))), this.table),
      el("p", { class: "hint" }, "Debrief videos: Video… on a recording, or coxswain-debrief (docs/debrief.md)."));
    window.setInterval(() => this.refresh(), 5000);
  }

  refresh(): void {
    this.conn()?.send({ case: "listRecordings", value: {} });
  }

  setEnabled(on: boolean): void {
    this.canChange = on;
    this.name.disabled = !on;
    this.syncButtons();
  }

  private syncButtons(): void {
    this.startBtn.disabled = !this.canChange || !!this.active;
    this.stopBtn.disabled = !this.canChange || !this.active;
  }

  update(s: State): void {
    // A replayed State carries the recording it was recorded into: not ours.
    const recording = s.replay ? "" : s.recording;
    if (recording !== this.active) {
      this.active = recording;
      this.refresh();
    }
    this.indicator.hidden = !this.active;
    this.indicator.textContent = `● REC ${this.active}`;
    this.syncButtons();
  }

  onList(l: RecordingList): void {
    this.table.replaceChildren(...l.recordings.map((r) => {
      const state = r.active ? "recording" : r.problem ? `damaged: ${r.problem}` : r.complete ? "complete" : "ended without end marker";
      return el("tr", { class: r.active ? "active" : r.problem ? "problem" : "", "data-name": r.name, title: `${r.started} · ${r.states} states, ${r.events} events${r.droppedStates ? `, ${r.droppedStates} states dropped` : ""}${r.scenario ? ` · scenario ${r.scenario}` : ""}` },
        el("td", {}, el("a", { href: `recordings/${encodeURIComponent(r.name)}`, download: r.name,
                               title: "Download the recording file", "data-testid": "recording-download" }, r.name)),
        el("td", {}, `${clock(r.simStartS)} +${clock(r.durationS)}`),
        el("td", {}, bytes(Number(r.sizeBytes))),
        el("td", {}, r.boats.join(", ")),
        el("td", { class: "rec-state" }, state),
        el("td", { class: "row-actions" }, ...this.rowActions.map((f) => f(r, this.canChange))));
    }));
    if (!l.recordings.length) this.table.append(el("tr", {}, el("td", { colspan: 6, class: "hint" }, "No recordings yet.")));
  }
}
