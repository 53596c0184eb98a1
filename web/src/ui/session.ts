// Session controls: pause / resume and the time scale, spawning boats and
// traffic vessels, removing traffic, loading a scenario (a file on the
// server, or one picked on this computer and sent as text).
import type { State } from "../gen/coxswain_pb.ts";
import type { Connection, Outcome } from "../net/connection.ts";
import { button, el, num, numberInput, panel } from "./dom.ts";
import type { Feedback } from "./feedback.ts";
import { fmt } from "./format.ts";
import { Section } from "./section.ts";

export class SessionPanel {
  readonly root: HTMLElement;
  private sections: Section[] = [];
  private pauseBtn: HTMLButtonElement;
  private runStatus: HTMLElement;
  private timeScale: HTMLInputElement;
  private timeSec: Section;
  private trafficList: HTMLElement;
  private trafficWay!: HTMLInputElement;
  private mapWaypoints = false;  // the waypoints field holds points placed on the map
  private clock: HTMLElement;

  constructor(private readonly conn: () => Connection | null, private readonly fb: Feedback) {
    const [p, body] = panel("Session", "session");
    this.root = p;

    // Pause / resume / time scale.
    this.runStatus = el("span", { class: "status" });
    this.clock = el("span", { class: "clock", "data-testid": "session-clock" });
    this.pauseBtn = button("Pause", "Freeze the exercise for everyone", "session-pause", () => {
      const paused = this.pauseBtn.dataset.paused === "1";
      void this.run(paused ? "resume" : "pause", this.runStatus, (c) =>
        c.command(paused ? { case: "resume", value: {} } : { case: "pause", value: {} }));
    });
    const ts = numberInput("time-scale", "Time scale", 1, { min: 0.01, max: 100, step: 0.25, unit: "×", title: "Sim seconds per wall second, 0.01..100" });
    this.timeScale = ts.input;
    this.timeSec = new Section("Time", "time", [el("div", { class: "actions" }, this.pauseBtn, this.clock, this.runStatus), ts.row],
      "Apply time scale", () => {
        void this.run("time scale", this.timeSec.status, (c) => c.command({ case: "timeScale", value: { scale: num(ts.input) } }))
          .then((o) => this.timeSec.applied(o.ok));
      });
    this.sections.push(this.timeSec);

    // Spawn a boat.
    const name = el("input", { type: "text", placeholder: "name, e.g. green", "data-testid": "spawn-name" }) as HTMLInputElement;
    const file = el("input", { type: "text", placeholder: "boat file on the server (empty = default)", "data-testid": "spawn-file" }) as HTMLInputElement;
    const sx = numberInput("spawn-x", "East", 0, { unit: "m" });
    const sy = numberInput("spawn-y", "North", 0, { unit: "m" });
    const sh = numberInput("spawn-heading", "Heading", 0, { min: 0, max: 360, unit: "°" });
    const spawn: Section = new Section("Spawn a boat", "spawn", [
      el("label", { class: "field" }, el("span", { class: "field-label" }, "Name"), name),
      el("label", { class: "field" }, el("span", { class: "field-label" }, "Boat file"), file), sx.row, sy.row, sh.row,
    ], "Spawn", () => {
      void this.run(`spawn ${name.value}`, spawn.status, (c) => c.command({
        case: "spawnBoat",
        value: { name: name.value.trim(), boatFile: file.value.trim(), spawn: { xM: num(sx.input), yM: num(sy.input), headingDeg: num(sh.input) } },
      })).then((o) => spawn.applied(o.ok));
    });
    this.sections.push(spawn);

    // Traffic.
    const tname = el("input", { type: "text", placeholder: "e.g. ferry", "data-testid": "traffic-name" }) as HTMLInputElement;
    const tlen = numberInput("traffic-length", "Length", 60, { min: 1, unit: "m" });
    const tbeam = numberInput("traffic-beam", "Beam", 12, { min: 1, unit: "m" });
    const theight = numberInput("traffic-height", "Height", 15, { min: 1, unit: "m" });
    const tspeed = numberInput("traffic-speed", "Speed", 8, { min: 0, unit: "kn" });
    const tway = el("input", { type: "text", value: "-300,200; 300,200", title: "Waypoints east,north in metres, separated by ;", "data-testid": "traffic-waypoints" }) as HTMLInputElement;
    const tloop = el("input", { type: "checkbox", checked: true }) as HTMLInputElement;
    this.trafficWay = tway;
    tway.addEventListener("input", () => { this.mapWaypoints = false; });
    this.trafficList = el("ul", { class: "traffic-list", "data-testid": "traffic-list" });
    const traffic: Section = new Section("Traffic vessels", "traffic", [
      el("label", { class: "field" }, el("span", { class: "field-label" }, "Name"), tname), tlen.row, tbeam.row, theight.row, tspeed.row,
      el("label", { class: "field" }, el("span", { class: "field-label" }, "Waypoints"), tway),
      el("label", { class: "check" }, tloop, " loop the legs"), this.trafficList,
    ], "Add vessel", () => {
      const waypoints = parseWaypoints(tway.value);
      if (!waypoints) {
        traffic.status.className = "status refused";
        traffic.status.textContent = "✗ waypoints: write east,north pairs in metres separated by ; (e.g. -300,200; 300,200)";
        return;
      }
      void this.run(`add vessel ${tname.value}`, traffic.status, (c) => c.command({
        case: "addTraffic",
        value: { def: { name: tname.value.trim(), lengthM: num(tlen.input), beamM: num(tbeam.input), heightM: num(theight.input),
                        speedMps: num(tspeed.input) * 1852 / 3600, loop: tloop.checked, waypoints } },
      })).then((o) => traffic.applied(o.ok));
    });
    this.sections.push(traffic);

    // Scenario.
    const path = el("input", { type: "text", placeholder: "scenario file on the server", "data-testid": "scenario-path" }) as HTMLInputElement;
    const upload = el("input", { type: "file", accept: ".json,application/json", "data-testid": "scenario-upload" }) as HTMLInputElement;
    const scenario: Section = new Section("Scenario", "scenario", [
      el("label", { class: "field" }, el("span", { class: "field-label" }, "Server file"), path),
      el("label", { class: "field" }, el("span", { class: "field-label" }, "or this computer's"), upload),
      el("p", { class: "hint" }, "Loading replaces every boat and vessel; a boat of the same name keeps its id, colour, trainee and channels."),
    ], "Load scenario", async () => {
      const f = upload.files?.[0];
      if (f) {
        const text = await f.text();
        void this.run(`load ${f.name}`, scenario.status, (c) => c.command({ case: "loadScenario", value: { source: { case: "json", value: text } } }));
      } else {
        void this.run(`load ${path.value}`, scenario.status, (c) => c.command({ case: "loadScenario", value: { source: { case: "path", value: path.value.trim() } } }));
      }
    });
    this.sections.push(scenario);

    // Save the live world as a scenario file on the server (SaveScenario).
    const saveName = el("input", { type: "text", placeholder: "e.g. mob drill 2", "data-testid": "save-scenario-name",
                                   title: "letters, digits, space, _ - . (no /); saved as NAME.json in the server's scenarios folder" }) as HTMLInputElement;
    const overwrite = el("input", { type: "checkbox", "data-testid": "save-scenario-overwrite" }) as HTMLInputElement;
    const save: Section = new Section("Save as scenario", "save-scenario", [
      el("label", { class: "field" }, el("span", { class: "field-label" }, "Name"), saveName),
      el("label", { class: "check" }, overwrite, " replace a saved scenario of that name"),
      el("p", { class: "hint" }, "Boats with their type, pose and reset pose, traffic, course, environment, drills and casualties to come; load it again by its name."),
    ], "Save scenario", () => {
      void this.run(`save scenario ${saveName.value.trim()}`, save.status, (c) => c.command({
        case: "saveScenario", value: { name: saveName.value.trim(), overwrite: overwrite.checked },
      })).then((o) => {
        save.applied(o.ok);
        if (o.ok && o.result?.savedPath) {
          save.status.textContent = `✓ saved ${o.result.savedPath}`;
          path.value = saveName.value.trim();
        }
      });
    });
    this.sections.push(save);

    body.append(...this.sections.map((s) => s.root));
  }

  /// A waypoint placed on the map (right click): the first replaces the
  /// example route, the next ones extend it; Add vessel sends the route.
  addWaypoint(xM: number, yM: number): void {
    const p = `${Math.round(xM)},${Math.round(yM)}`;
    this.trafficWay.value = this.mapWaypoints && this.trafficWay.value.trim() ? `${this.trafficWay.value}; ${p}` : p;
    this.mapWaypoints = true;
    this.trafficWay.dispatchEvent(new Event("input", { bubbles: true }));
    this.mapWaypoints = true;
    this.trafficWay.scrollIntoView({ block: "nearest" });
  }

  /// Pause or resume (the Space shortcut).
  togglePause(): void {
    this.pauseBtn.click();
  }

  private run(what: string, status: HTMLElement, send: (c: Connection) => Promise<Outcome>): Promise<Outcome> {
    const c = this.conn();
    if (!c) return Promise.resolve({ ok: false, code: 0, reason: "not connected" });
    return this.fb.run(c, what, status, send);
  }

  setEnabled(on: boolean): void {
    for (const s of this.sections) s.setEnabled(on);
    for (const b of this.trafficList.querySelectorAll("button")) (b as HTMLButtonElement).disabled = !on;
  }

  update(s: State, canChange: boolean): void {
    const env = s.environment;
    const paused = !!env?.paused;
    this.pauseBtn.dataset.paused = paused ? "1" : "0";
    this.pauseBtn.textContent = paused ? "Resume" : "Pause";
    this.clock.textContent = `${paused ? "paused" : "running"} · ${fmt(env?.timeScale, 2)}×`;
    this.timeSec.fill(() => { this.timeScale.value = fmt(env?.timeScale, 2); });
    const key = s.traffic.map((t) => `${t.id}:${t.name}`).join(",");
    if (this.trafficList.dataset.key !== key) {
      this.trafficList.dataset.key = key;
      this.trafficList.replaceChildren(...s.traffic.map((t) => {
        const status = el("span", { class: "status" });
        const rm = button("Remove", `Take ${t.name} out of the exercise`, `traffic-remove-${t.id}`, () => {
          void this.run(`remove ${t.name}`, status, (c) => c.command({ case: "removeTraffic", value: { trafficId: t.id } }));
        });
        rm.disabled = !canChange;
        return el("li", {}, `${t.name} — ${fmt(t.lengthM, 0)} × ${fmt(t.beamM, 0)} m, ${fmt(t.speedMps * 3600 / 1852, 1)} kn `, rm, status);
      }));
    }
  }
}

/// "x,y; x,y" -> waypoints, or null if it does not parse.
export function parseWaypoints(text: string): { xM: number; yM: number; headingDeg: number }[] | null {
  const out = [];
  for (const part of text.split(";").map((p) => p.trim()).filter(Boolean)) {
    const xy = part.split(",").map((v) => Number(v.trim()));
    if (xy.length !== 2 || !xy.every(Number.isFinite)) return null;
    out.push({ xM: xy[0], yM: xy[1], headingDeg: 0 });
  }
  return out.length ? out : null;
}
