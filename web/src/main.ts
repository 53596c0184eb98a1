// The coxswain instructor console: log in (the instructor token, or watch
// as an observer), then the live map, boats and plots, environment and
// session controls, platform, channel video and the event log, all fed by
// one WebSocket to the server that served this page.
import "uplot/dist/uPlot.min.css";
import "./style.css";
import { Role } from "./gen/coxswain_pb.ts";
import { Store, stats } from "./model/store.ts";
import { Connection, type LinkStatus } from "./net/connection.ts";
import { BoatsPanel } from "./ui/boats.ts";
import { CasualtiesPanel } from "./ui/casualties.ts";
import { button, el } from "./ui/dom.ts";
import { EnvironmentPanel } from "./ui/environment.ts";
import { EventsPanel } from "./ui/events.ts";
import { Feedback, refusalText } from "./ui/feedback.ts";
import { clock, fmt } from "./ui/format.ts";
import { MapView } from "./ui/map.ts";
import { PlatformPanel } from "./ui/platform.ts";
import { DebriefPanel } from "./ui/debrief.ts";
import { RecordingsPanel } from "./ui/recordings.ts";
import { ReplayBar } from "./ui/replay.ts";
import { ResultsPanel } from "./ui/results.ts";
import { ScoreboardPanel } from "./ui/scoreboard.ts";
import { SessionPanel } from "./ui/session.ts";
import { units, type DistanceUnit, type SpeedUnit } from "./ui/units.ts";
import { VideoPanel } from "./ui/video.ts";

const store = new Store();
const fb = new Feedback(store);
let conn: Connection | null = null;
const getConn = () => conn;

// ---------------------------------------------------------------- layout
const status = el("span", { class: "link", "data-testid": "link-status" }, "not connected");
const roleBadge = el("span", { class: "role", "data-testid": "role" }, "");
const simClock = el("span", { class: "simclock", "data-testid": "sim-clock" }, "");
const health = el("span", { class: "health", "data-testid": "loop-health" }, "");
const recordings = new RecordingsPanel(getConn, fb);
const replay = new ReplayBar(getConn, fb);
recordings.rowActions.push((r, enabled) => {
  const b = el("button", { "data-testid": "recording-replay", title: "Replay through the live stream (the live world is held)",
                           disabled: !enabled || r.active || !r.states }, "▶ Replay") as HTMLButtonElement;
  b.onclick = () => replay.start(r.name);
  return b;
});
const debrief = new DebriefPanel(getConn, fb);
recordings.body.append(debrief.root);
recordings.rowActions.push((r) => button("Video…", "Make a debrief video of this recording", "recording-make-video", () => debrief.select(r)));
const logout = el("button", { "data-testid": "logout", title: "Leave and log in again" }, "Log out") as HTMLButtonElement;
// Display units (remembered in this browser): speeds kn or m/s, distances m or nm.
const speedUnit = el("select", { "data-testid": "units-speed", title: "Speeds in knots or metres per second" },
  el("option", { value: "kn" }, "kn"), el("option", { value: "m/s" }, "m/s")) as HTMLSelectElement;
const distanceUnit = el("select", { "data-testid": "units-distance", title: "Distances in metres or nautical miles" },
  el("option", { value: "m" }, "m"), el("option", { value: "nm" }, "nm")) as HTMLSelectElement;
speedUnit.value = units.speed;
distanceUnit.value = units.distance;
const setUnits = () => units.set(speedUnit.value as SpeedUnit, distanceUnit.value as DistanceUnit);
speedUnit.onchange = setUnits;
distanceUnit.onchange = setUnits;
const unitsBox = el("span", { class: "units", title: "Display units" }, speedUnit, distanceUnit);
const header = el("header", {}, el("h1", {}, "coxswain"), el("span", { class: "sub" }, "instructor console"),
  roleBadge, status, simClock, health, recordings.indicator, unitsBox, logout);

const map = new MapView(store);
const boats = new BoatsPanel(store, getConn, fb);
const env = new EnvironmentPanel(getConn, fb);
const session = new SessionPanel(getConn, fb);
const platform = new PlatformPanel();
const video = new VideoPanel(getConn);
const events = new EventsPanel(store);
const scoreboard = new ScoreboardPanel(getConn, fb);
const results = new ResultsPanel(getConn);
const casualties = new CasualtiesPanel(getConn, fb);
const observerNote = el("div", { class: "observer-note", "data-testid": "observer-note", hidden: true },
  "Observer: you can watch everything; log in with the instructor token to change anything.");

const select = (id: number) => {
  map.selected = id;
  boats.select(id);
  casualties.selected = id;
  platform.update(store.boat(id));
};
map.onSelect = select;
// A squall line is sent to reach the boats' centre (the origin without boats).
env.squallTarget = () => {
  const b = store.state?.boats ?? [];
  if (!b.length) return [0, 0];
  return [b.reduce((a, x) => a + (x.positionM?.x ?? 0), 0) / b.length, b.reduce((a, x) => a + (x.positionM?.y ?? 0), 0) / b.length];
};
// Right click on the map (instructors): move the selected boat there, spawn a
// boat there, or place traffic waypoints.
map.onAction = (a) => {
  const c = conn;
  if (!c) return;
  if (a.kind === "move-boat") {
    const b = store.boat(a.boatId);
    void fb.run(c, `${b?.name ?? "boat"} moved`, null, (cc) => cc.command({ case: "resetBoat",
      value: { boatId: a.boatId, pose: { xM: a.xM, yM: a.yM, headingDeg: a.headingDeg } } }));
  } else if (a.kind === "spawn-boat") {
    void fb.run(c, "boat spawned", null, (cc) => cc.command({ case: "spawnBoat",
      value: { name: "", boatFile: "", spawn: { xM: a.xM, yM: a.yM, headingDeg: a.headingDeg } } }));
  } else if (a.kind === "person-here") {
    casualties.place(a.xM, a.yM);
  } else if (a.kind === "buoy-add") {
    void fb.run(c, "buoy placed", null, (cc) => cc.command({ case: "setBuoy",
      value: { name: "", xM: a.xM, yM: a.yM, side: a.side } }));
  } else if (a.kind === "buoy-move") {
    const name = store.course?.buoys[a.index]?.name ?? `buoy ${a.index}`;
    void fb.run(c, `buoy ${name} moved`, null, (cc) => cc.command({ case: "setBuoy",
      value: { index: a.index, name: "", xM: a.xM, yM: a.yM } }));
  } else if (a.kind === "buoy-remove") {
    const name = store.course?.buoys[a.index]?.name ?? `buoy ${a.index}`;
    void fb.run(c, `buoy ${name} removed`, null, (cc) => cc.command({ case: "removeBuoy", value: { index: a.index } }));
  } else if (a.kind === "reset-pose") {
    const b = store.boat(a.boatId);
    void fb.run(c, `${b?.name ?? "boat"}'s reset pose set`, null, (cc) => cc.command({ case: "setResetPose",
      value: { boatId: a.boatId, pose: { xM: a.xM, yM: a.yM, headingDeg: a.headingDeg } } }));
  } else {
    session.addWaypoint(a.xM, a.yM);
  }
};
boats.onSelect = select;
boats.onFollow = (id) => map.setFollow(id);

const app = el("div", { class: "app", hidden: true, "data-testid": "console" },
  header,
  el("main", {},
    el("div", { class: "col left" }, observerNote, env.root, casualties.root, session.root),
    el("div", { class: "col centre" }, replay.root, map.root, scoreboard.root, boats.root, results.root),
    el("div", { class: "col right" }, platform.root, video.root, recordings.root, events.root)));
document.body.append(app);

// ---------------------------------------------------------------- login
const params = new URLSearchParams(location.search);
const tokenIn = el("input", { type: "password", id: "token", placeholder: "instructor token", autocomplete: "current-password", "data-testid": "login-token" }) as HTMLInputElement;
const nameIn = el("input", { type: "text", id: "who", value: sessionStorage.getItem("cox.who") ?? "instructor", "data-testid": "login-name" }) as HTMLInputElement;
const loginMsg = el("p", { class: "login-msg", "data-testid": "login-message" });
const asInstructor = el("button", { type: "submit", "data-testid": "login-instructor" }, "Log in as instructor") as HTMLButtonElement;
const asObserver = el("button", { type: "button", "data-testid": "login-observer" }, "Watch as observer") as HTMLButtonElement;
const loginForm = el("form", { class: "login", "data-testid": "login" },
  el("h1", {}, "coxswain"), el("p", {}, "Instructor console"),
  el("label", {}, "Your name", nameIn), el("label", {}, "Token", tokenIn),
  el("div", { class: "actions" }, asInstructor, asObserver), loginMsg) as HTMLFormElement;
document.body.append(loginForm);

function wsUrl(): string {
  const explicit = params.get("ws");
  if (explicit) return explicit;
  const proto = location.protocol === "https:" ? "wss:" : "ws:";
  return `${proto}//${location.host}/ws`;
}

/// The host a ?ws= URL points at when it is not the server that served this
/// page ("" when it is, or when there is no ?ws=). The token must not go to
/// another host on the strength of a link (issue 14): the instructor says so.
function foreignWsHost(): string {
  const explicit = params.get("ws");
  if (!explicit) return "";
  try {
    const u = new URL(explicit, location.href);
    return u.host === location.host ? "" : u.host || explicit;
  } catch {
    return explicit;
  }
}
let foreignConfirmed = false;
const foreignNote = el("p", { class: "login-warning", "data-testid": "login-foreign", hidden: true });
const foreignYes = el("button", { type: "button", "data-testid": "login-foreign-confirm" }) as HTMLButtonElement;
if (foreignWsHost()) {
  foreignNote.hidden = false;
  foreignNote.textContent = `This link connects the console to ${foreignWsHost()}, not to ${location.host} ` +
    "that served this page. Your instructor token would be sent there.";
  foreignYes.textContent = `Send my token to ${foreignWsHost()}`;
  foreignNote.append(el("br", {}), foreignYes);
  loginForm.insertBefore(foreignNote, loginMsg);
}
foreignYes.onclick = () => { foreignConfirmed = true; foreignNote.hidden = true; login(Role.INSTRUCTOR); };

/// The download cookie: recordings and debrief videos are the instructor's
/// (the server asks for the token); SameSite keeps other sites from using it.
function setTokenCookie(token: string | null): void {
  const secure = location.protocol === "https:" ? "; Secure" : "";
  document.cookie = token
    ? `cox_token=${encodeURIComponent(token)}; Path=/; SameSite=Strict${secure}`
    : `cox_token=; Path=/; Max-Age=0; SameSite=Strict${secure}`;
}

function setEnabled(on: boolean): void {
  env.setEnabled(on);
  session.setEnabled(on);
  boats.setEnabled(on);
  recordings.setEnabled(on);
  replay.setEnabled(on);
  debrief.setEnabled(on);
  scoreboard.setEnabled(on);
  casualties.setEnabled(on);
  map.actionsEnabled = on;
  observerNote.hidden = on;
}

function login(role: Role.INSTRUCTOR | Role.OBSERVER): void {
  if (role === Role.INSTRUCTOR && foreignWsHost() && !foreignConfirmed) {
    loginMsg.textContent = `Not connected: confirm above that your token may go to ${foreignWsHost()}.`;
    loginForm.hidden = false;
    app.hidden = true;
    foreignYes.focus();
    return;
  }
  const identity = nameIn.value.trim() || "console";
  sessionStorage.setItem("cox.who", identity);
  if (role === Role.INSTRUCTOR) sessionStorage.setItem("cox.token", tokenIn.value);
  sessionStorage.setItem("cox.role", role === Role.INSTRUCTOR ? "instructor" : "observer");
  conn?.stop();
  store.resetHistory();
  conn = new Connection(wsUrl(), { role, token: tokenIn.value, identity }, {
    status: (s: LinkStatus, detail: string) => {
      status.className = `link ${s}`;
      status.textContent = { connecting: "connecting…", open: "live", reconnecting: "reconnecting…", refused: "refused", stopped: "logged out" }[s];
      status.title = detail;
      if (s === "reconnecting") status.textContent = `reconnecting… (${detail})`;
    },
    welcome: (w) => {
      loginForm.hidden = true;
      app.hidden = false;
      const instructor = w.role === Role.INSTRUCTOR;
      roleBadge.textContent = instructor ? `instructor ${identity}` : "observer";
      roleBadge.className = `role ${instructor ? "instructor" : "observer"}`;
      setEnabled(instructor);
      // Same-origin only: a foreign server's console sets its own.
      setTokenCookie(instructor && !foreignWsHost() ? tokenIn.value : null);
      video.resubscribe();
      debrief.refresh();
      results.refresh();
      store.log({ simTime: store.state?.simTimeS ?? 0, who: w.server, what: "connected", oldValue: "",
                  newValue: `${instructor ? "instructor" : "observer"} session ${w.sessionId}`, kind: "info" });
    },
    refused: (r) => {
      loginMsg.textContent = `The server refused: ${r.reason}`;
      loginForm.hidden = false;
      app.hidden = true;
      sessionStorage.removeItem("cox.role");
      sessionStorage.removeItem("cox.token");  // a refused token is not kept either
    },
    state: (s) => store.onState(s),
    event: (e) => store.onEvent(e),
    channelList: (l) => { store.channels = l; video.onList(l); },
    channelFrame: (f) => video.onFrame(f),
    recordingList: (l) => { recordings.onList(l); debrief.onList(l); },
    debriefJobs: (l) => debrief.onJobs(l),
    resultList: (l) => results.onList(l),
    error: (code, reason) => {
      fb.toast(`server: ${refusalText({ code, reason })}`, "refused");
      store.log({ simTime: store.state?.simTimeS ?? 0, who: "server", what: "error", oldValue: "", newValue: reason, kind: "error" });
    },
  });
  conn.start();
  // For a developer at the devtools of a Vite dev build (`npm run dev`) only:
  // the live objects. A production bundle has no such handle (the live
  // instructor connection is not a global); tests read the screen.
  if (import.meta.env.DEV) (window as unknown as { coxswain: unknown }).coxswain = { store, connection: conn, map, stats };
}

loginForm.onsubmit = (e) => { e.preventDefault(); login(Role.INSTRUCTOR); };
asObserver.onclick = () => login(Role.OBSERVER);
logout.onclick = () => {
  conn?.stop();
  conn = null;
  // Logged out means the token is gone from this tab too (not only the role).
  sessionStorage.removeItem("cox.role");
  sessionStorage.removeItem("cox.token");
  setTokenCookie(null);
  tokenIn.value = "";
  app.hidden = true;
  loginForm.hidden = false;
  loginMsg.textContent = "Logged out.";
};

let lastBehind = -1;
let behindUntil = 0;

// Views redraw from the store at 10 Hz (the map itself at the display rate).
let lastUi = 0;
store.subscribe(() => {
  const now = performance.now();
  if (now - lastUi < 100) return;
  lastUi = now;
  const s = store.state!;
  const t0 = performance.now();
  simClock.textContent = `sim ${clock(s.simTimeS)}${s.environment?.paused ? " (paused)" : ""} · ${fmt(s.environment?.timeScale, 2)}×`;
  const l = s.loop;
  // Loop health in words: a late loop (jitter p99 over 20 ms, or a resync to
  // wall time since the last look) is a warning the instructor can see.
  if (l) {
    const behind = Number(l.behindEvents);
    const fellBehind = behind > lastBehind && lastBehind >= 0;
    lastBehind = behind;
    if (fellBehind) behindUntil = performance.now() + 10000;
    const late = l.tickJitterP99Us > 20000 || performance.now() < behindUntil;
    health.textContent = `step ${fmt(l.stepCostUs / 1000, 2)} ms · jitter p99 ${fmt(l.tickJitterP99Us / 1000, 1)} ms · ` +
      `${l.clients} clients${late ? " · ⚠ server falling behind real time" : ""}`;
    health.classList.toggle("warn", late);
    health.title = late
      ? `The real-time loop is late (wake-up jitter p99 ${fmt(l.tickJitterP99Us / 1000, 1)} ms; resynced ${behind} times): the machine is overloaded — fewer channels or clients, or a lower physics rate`
      : "Real-time loop: physics step cost, wake-up jitter (99th percentile), clients connected";
  } else {
    health.textContent = "";
  }
  env.simTimeS = s.simTimeS;
  if (s.environment) env.update(s.environment);
  boats.update(s.boats);
  casualties.update(s);
  if (!store.boat(map.selected) && s.boats.length) select(s.boats[0].id);
  platform.update(store.boat(map.selected));
  session.update(s, conn?.role === Role.INSTRUCTOR);
  recordings.update(s);
  replay.update(s);
  scoreboard.update(s, store.course);
  results.update(store.course);
  stats.panels.add(performance.now() - t0);
});

// Keyboard shortcuts (not while typing in a field): Space pause/resume,
// F follow the next boat, Esc stop following and measuring, + / - zoom,
// A fit all, R range and bearing.
document.addEventListener("keydown", (e) => {
  const t = e.target as HTMLElement;
  if (app.hidden || e.ctrlKey || e.metaKey || e.altKey) return;
  if (t && (t.tagName === "INPUT" || t.tagName === "SELECT" || t.tagName === "TEXTAREA" || t.isContentEditable)) return;
  const key = e.key.toLowerCase();
  if (key === " " && conn?.role === Role.INSTRUCTOR) session.togglePause();
  else if (key === "f") map.followNext();
  else if (key === "escape") { map.setFollow(0); map.setMeasuring(false); }
  else if (key === "+" || key === "=") map.zoom(1.5);
  else if (key === "-") map.zoom(1 / 1.5);
  else if (key === "a") { map.setFollow(0); map.fitAll(); }
  else if (key === "r") map.setMeasuring(true);
  else return;
  e.preventDefault();
});

// Reload keeps the login of this tab (sessionStorage), ?observer watches at once.
if (params.has("observer")) {
  login(Role.OBSERVER);
} else if (sessionStorage.getItem("cox.role") === "instructor") {
  tokenIn.value = sessionStorage.getItem("cox.token") ?? "";
  login(Role.INSTRUCTOR);
} else if (sessionStorage.getItem("cox.role") === "observer") {
  login(Role.OBSERVER);
}
