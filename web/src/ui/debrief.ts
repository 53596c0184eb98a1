// Debrief videos: "Make video" for a recording (boat, camera, sim time
// range) asks the server to run coxswain-debrief as a background job
// (MakeDebrief, docs/debrief.md); the jobs and their progress come in
// DebriefJobs. A finished job's MP4 plays in a <video> (the web port answers
// Range requests, so it seeks) and downloads, with its track and telemetry
// plots and its summary beside it. The recordings panel hosts it: each row
// gets a "Make video" button that fills in the form.
import { DebriefJobStatus, type DebriefJob, type DebriefJobs, type RecordingInfo, type RecordingList } from "../gen/coxswain_pb.ts";
import type { Connection } from "../net/connection.ts";
import { button, el } from "./dom.ts";
import type { Feedback } from "./feedback.ts";
import { clock } from "./format.ts";

const kStatus: Record<number, string> = {
  [DebriefJobStatus.DEBRIEF_QUEUED]: "queued",
  [DebriefJobStatus.DEBRIEF_RUNNING]: "running",
  [DebriefJobStatus.DEBRIEF_DONE]: "done",
  [DebriefJobStatus.DEBRIEF_FAILED]: "failed",
  [DebriefJobStatus.DEBRIEF_CANCELLED]: "cancelled",
};

interface Summary {
  boat: string; time_s: number; distance_m: number; max_speed_kn: number; mean_speed_kn: number;
  max_rpm: number; events: { sim_time_s: number; caption: string }[]; truncated: boolean; problem: string;
}

export class DebriefPanel {
  readonly root: HTMLElement;
  private recording: HTMLSelectElement;
  private boat: HTMLSelectElement;
  private camera: HTMLSelectElement;
  private from: HTMLInputElement;
  private to: HTMLInputElement;
  private makeBtn: HTMLButtonElement;
  private status: HTMLElement;
  private jobs: HTMLElement;
  private viewer: HTMLElement;
  private list: RecordingInfo[] = [];
  private shownJob = 0n;
  private wantRequest = 0n;  // request id of our last MakeDebrief: show its video when done
  private canChange = false;

  constructor(private readonly conn: () => Connection | null, private readonly fb: Feedback) {
    const select = (testid: string, title: string, options: string[] = []) => {
      const s = el("select", { "data-testid": testid, title }) as HTMLSelectElement;
      s.append(...options.map((o) => el("option", { value: o }, o)));
      return s;
    };
    const field = (label: string, input: HTMLElement, unit = "") =>
      el("label", { class: "field" }, el("span", { class: "field-label" }, label), input, unit ? el("span", { class: "unit" }, unit) : null);
    const number = (testid: string, title: string) =>
      el("input", { type: "number", step: "any", min: 0, "data-testid": testid, title }) as HTMLInputElement;
    this.recording = select("debrief-recording", "The recording to make the video of");
    this.recording.onchange = () => this.fillRecording();
    this.boat = select("debrief-boat", "The boat the camera rides on and the HUD shows");
    this.camera = select("debrief-camera", "helm: the driver's view; chase: behind the boat; top: from above; 2x2: all three and live plots",
                         ["chase", "helm", "top", "2x2"]);
    this.from = number("debrief-from", "Start, sim time [s]");
    this.to = number("debrief-to", "End, sim time [s]");
    this.status = el("span", { class: "status", "data-testid": "debrief-status" });
    this.makeBtn = button("Make video", "Render the debrief video, plots and summary on the server (a background job)",
                          "debrief-make", () => this.make());
    this.jobs = el("div", { class: "debrief-jobs", "data-testid": "debrief-jobs" });
    this.viewer = el("div", { class: "debrief-viewer", "data-testid": "debrief-viewer", hidden: true });
    this.root = el("div", { class: "debrief", "data-testid": "debrief" },
      el("h3", {}, "Debrief video"),
      el("div", { class: "actions" }, field("Recording", this.recording), field("Boat", this.boat), field("Camera", this.camera)),
      el("div", { class: "actions" }, field("From", this.from, "s"), field("To", this.to, "s"), this.makeBtn, this.status),
      this.jobs, this.viewer);
    this.setEnabled(false);
  }

  setEnabled(on: boolean): void {
    this.canChange = on;
    for (const e of [this.recording, this.boat, this.camera, this.from, this.to, this.makeBtn]) e.disabled = !on;
    this.jobs.querySelectorAll("button").forEach((b) => { (b as HTMLButtonElement).disabled = !on; });
  }

  /// The recordings panel's row button: this recording in the form.
  select(r: RecordingInfo): void {
    this.recording.value = r.name;
    this.fillRecording();
    this.root.scrollIntoView({ block: "nearest" });
  }

  refresh(): void {
    this.conn()?.send({ case: "listDebriefs", value: {} });
  }

  onList(l: RecordingList): void {
    this.list = l.recordings.filter((r) => !r.active && !r.problem.startsWith("not a"));
    const keep = this.recording.value;
    this.recording.replaceChildren(...this.list.map((r) => el("option", { value: r.name }, r.name)));
    if (this.list.some((r) => r.name === keep)) this.recording.value = keep;
    if (keep !== this.recording.value || !this.boat.options.length) this.fillRecording();
  }

  private fillRecording(): void {
    const r = this.list.find((x) => x.name === this.recording.value);
    this.boat.replaceChildren(...(r?.boats ?? []).map((b) => el("option", { value: b }, b)));
    // Rounded outwards: the whole recording (coxswain-debrief clamps to it).
    this.from.value = r ? (Math.floor(r.simStartS * 10) / 10).toFixed(1) : "";
    this.to.value = r ? (Math.ceil(r.simEndS * 10) / 10).toFixed(1) : "";
  }

  private make(): void {
    const c = this.conn();
    if (!c || !this.recording.value) return;
    const fromS = Number(this.from.value), toS = Number(this.to.value);
    void this.fb.run(c, "make video", this.status, async (cc) => {
      const o = await cc.command({ case: "makeDebrief", value: {
        recording: this.recording.value, boat: this.boat.value, camera: this.camera.value, fromS, toS } });
      if (o.ok && o.result) this.wantRequest = o.result.requestId;
      return o;
    });
  }

  private cancel(id: bigint): void {
    const c = this.conn();
    if (!c) return;
    void this.fb.run(c, `cancel debrief job ${id}`, this.status, (cc) => cc.command({ case: "cancelDebrief", value: { jobId: id } }));
  }

  onJobs(l: DebriefJobs): void {
    const jobs = [...l.jobs].reverse();  // newest first
    this.jobs.replaceChildren(...jobs.slice(0, 6).map((j) => this.jobRow(j)));
    const mine = l.jobs.find((j) => this.wantRequest && j.requestId === this.wantRequest && j.status === DebriefJobStatus.DEBRIEF_DONE);
    if (mine && mine.id !== this.shownJob) {
      this.wantRequest = 0n;
      this.show(mine);
    }
  }

  private jobRow(j: DebriefJob): HTMLElement {
    const state = kStatus[j.status] ?? "?";
    const range = j.toS > 0 ? `${clock(j.fromS)}–${clock(j.toS)}` : "whole";
    const running = j.status === DebriefJobStatus.DEBRIEF_RUNNING;
    const pct = Math.round(100 * j.progress);
    const detail = running ? `${j.phase} ${pct}%${j.etaS >= 0 ? `, ${Math.ceil(j.etaS)} s left` : ""}` :
                   j.status === DebriefJobStatus.DEBRIEF_FAILED ? j.error : state;
    const row = el("div", { class: `debrief-job ${state}`, "data-testid": "debrief-job", "data-id": String(j.id), "data-status": state },
      el("span", { class: "what" }, `#${j.id} ${j.recording} · ${j.boat || "first boat"} · ${j.camera} · ${range}`),
      running ? el("progress", { max: 100, value: j.phase === "video" ? pct : 0, "data-testid": "debrief-progress" }) : null,
      el("span", { class: "detail", "data-testid": "debrief-detail" }, detail));
    if (j.status === DebriefJobStatus.DEBRIEF_QUEUED || running) {
      const b = button("✕ Cancel", "Stop this job; its partial outputs are removed", "debrief-cancel", () => this.cancel(j.id));
      b.disabled = !this.canChange;
      row.append(b);
    }
    if (j.status === DebriefJobStatus.DEBRIEF_DONE) row.append(button("▶ Show", "Play the video with its plots and summary", "debrief-show", () => this.show(j)));
    return row;
  }

  private show(j: DebriefJob): void {
    this.shownJob = j.id;
    const url = (f: string) => `${j.folder}${f}`;
    const has = (f: string) => j.files.includes(f);
    const video = has("video.mp4")
      ? el("video", { controls: true, preload: "auto", src: url("video.mp4"), "data-testid": "debrief-video" }) : null;
    const summary = el("div", { class: "debrief-summary", "data-testid": "debrief-summary" }, "loading summary…");
    const links = el("div", { class: "actions" }, ...j.files.map((f) =>
      el("a", { href: url(f), download: `${j.recording.replace(/\.coxrec$/, "")}-${f}`, "data-testid": `debrief-file-${f}` }, `⬇ ${f}`)));
    this.viewer.replaceChildren(
      ...[el("h4", {}, `#${j.id} ${j.recording} · ${j.boat || "first boat"} · ${j.camera}`), video, links].filter((e): e is HTMLElement => e !== null),
      el("div", { class: "debrief-plots" },
        has("track.png") ? el("img", { src: url("track.png"), alt: "track plot", "data-testid": "debrief-track" }) : null,
        has("telemetry.png") ? el("img", { src: url("telemetry.png"), alt: "telemetry plot", "data-testid": "debrief-telemetry" }) : null),
      summary);
    this.viewer.hidden = false;
    if (has("summary.json")) {
      void fetch(url("summary.json")).then((r) => r.json() as Promise<Summary>).then((s) => {
        const row = (k: string, v: string) => el("tr", {}, el("th", {}, k), el("td", {}, v));
        summary.replaceChildren(el("table", {},
          row("Boat", s.boat), row("Time", `${s.time_s.toFixed(1)} s`), row("Distance", `${s.distance_m.toFixed(0)} m`),
          row("Max speed", `${s.max_speed_kn.toFixed(1)} kn`), row("Mean speed", `${s.mean_speed_kn.toFixed(1)} kn`),
          row("Max rpm", s.max_rpm.toFixed(0)), row("Events", String(s.events.length)),
          ...s.events.map((e) => row(clock(e.sim_time_s), e.caption)),
          s.truncated ? row("Warning", s.problem) : null));
      }).catch(() => { summary.textContent = "no summary"; });
    }
  }
}
