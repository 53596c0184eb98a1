// What the console knows: the newest State, each boat's track and recent
// telemetry, the event log and the live channels. Fed by the connection;
// read by the views, which redraw from it at their own pace (the State
// arrives at up to 60 Hz; nothing here touches the DOM).
import type { BoatHull, BoatState, ChannelList, Course, Event as WireEvent, State } from "../gen/coxswain_pb.ts";

export interface TrackPoint {
  t: number;  // sim time [s]
  x: number;  // east [m]
  y: number;  // north [m]
}

/// Recent telemetry of one boat, sampled at kTelemetryHz, oldest first.
export class Telemetry {
  t: number[] = [];
  speedKn: number[] = [];
  headingDeg: number[] = [];
  rpm: number[] = [];
  throttlePct: number[] = [];
  helmDeg: number[] = [];
  rollDeg: number[] = [];
  pitchDeg: number[] = [];

  push(t: number, b: BoatState): void {
    this.t.push(t);
    this.speedKn.push(b.speedKn);
    this.headingDeg.push(b.headingDeg);
    this.rpm.push(b.engineRpm);
    this.throttlePct.push(b.throttle * 100);
    this.helmDeg.push(b.helmDeg);
    this.rollDeg.push(b.rollDeg);
    this.pitchDeg.push(b.pitchDeg);
  }

  /// Drops samples older than `t0`.
  trim(t0: number): void {
    let n = 0;
    while (n < this.t.length && this.t[n] < t0) n++;
    if (n === 0) return;
    for (const a of [this.t, this.speedKn, this.headingDeg, this.rpm, this.throttlePct, this.helmDeg,
                     this.rollDeg, this.pitchDeg]) {
      a.splice(0, n);
    }
  }

  clear(): void {
    this.trim(Number.POSITIVE_INFINITY);
  }
}

export const kTrackMinutes = 10;      // track drawn on the map
export const kTelemetryMinutes = 10;  // plots can show up to this
const kTrackHz = 2;
const kTelemetryHz = 5;
const kMaxEvents = 300;

export interface LoggedEvent {
  wall: Date;
  simTime: number;
  who: string;
  what: string;
  oldValue: string;
  newValue: string;
  kind: "event" | "refused" | "error" | "info";
}

/// The last kStatWindow samples of a cost [ms], for the benchmark and devtools.
export class CostWindow {
  private v: number[] = [];
  add(ms: number): void {
    this.v.push(ms);
    if (this.v.length > kStatWindow) this.v.shift();
  }
  /// mean, p99 and max [ms] over the window, and the sample count.
  summary(): { mean: number; p99: number; max: number; n: number } {
    const s = [...this.v].sort((a, b) => a - b);
    const n = s.length;
    if (!n) return { mean: 0, p99: 0, max: 0, n: 0 };
    return { mean: s.reduce((a, b) => a + b, 0) / n, p99: s[Math.min(n - 1, Math.floor(n * 0.99))], max: s[n - 1], n };
  }
}
const kStatWindow = 2000;

/// What the console costs the browser: decoding States, the store, drawing the map.
export const stats = {
  decode: new CostWindow(), store: new CostWindow(), map: new CostWindow(), panels: new CostWindow(),
  /// The newest State message as it came off the socket, and its size.
  lastStateBytes: null as Uint8Array | null,
  /// Decodes lastStateBytes n times; mean ms per decode (set by the connection).
  decodeLoop: (_n: number): number => NaN,
};

export class Store {
  state: State | null = null;
  /// Wall time (performance.now) the newest State arrived.
  stateArrivedMs = 0;
  statesReceived = 0;
  tracks = new Map<number, TrackPoint[]>();
  telemetry = new Map<number, Telemetry>();
  events: LoggedEvent[] = [];
  channels: ChannelList | null = null;
  /// The course's buoys: sent once a second, not in every State.
  course: Course | null = null;
  courseRevision = -1;
  /// Each boat type's hull (State.hulls: after a change and once a second), by BoatState.boatType.
  hulls = new Map<string, BoatHull>();
  hullsRevision = -1;
  private lastTrackT = new Map<number, number>();
  private lastTelemetryT = new Map<number, number>();
  private listeners = new Set<() => void>();
  private eventListeners = new Set<(e: LoggedEvent) => void>();
  private seenEvents = new Set<string>();

  onState(s: State): void {
    const t0 = performance.now();
    this.ingest(s);
    stats.store.add(performance.now() - t0);
    for (const l of this.listeners) l();
  }

  private ingest(s: State): void {
    const t = s.simTimeS;
    if (this.state && t + 1e-6 < this.state.simTimeS) {
      // Time went backwards: a new server or a reloaded scenario. Old tracks lie.
      this.resetHistory();
    }
    this.state = s;
    if (s.course) {
      this.course = s.course;
      this.courseRevision = s.courseRevision;
    } else if (s.courseRevision !== this.courseRevision && this.course) {
      this.course = null;  // stale: the next full one comes within a second
    }
    if (s.hulls.length && s.hullsRevision !== this.hullsRevision) {
      this.hulls = new Map(s.hulls.map((h) => [h.boatType, h]));
      this.hullsRevision = s.hullsRevision;
    }
    this.stateArrivedMs = performance.now();
    this.statesReceived++;
    const live = new Set<number>();
    for (const b of s.boats) {
      live.add(b.id);
      const x = b.positionM?.x ?? 0;
      const y = b.positionM?.y ?? 0;
      let track = this.tracks.get(b.id);
      if (!track) this.tracks.set(b.id, (track = []));
      const lt = this.lastTrackT.get(b.id);
      if (lt === undefined || t - lt >= 1 / kTrackHz) {
        // A jump of more than 50 m between samples is a reset: start afresh.
        const last = track[track.length - 1];
        if (last && Math.hypot(x - last.x, y - last.y) > 50) track.length = 0;
        track.push({ t, x, y });
        this.lastTrackT.set(b.id, t);
        while (track.length && track[0].t < t - kTrackMinutes * 60) track.shift();
      }
      let tel = this.telemetry.get(b.id);
      if (!tel) this.telemetry.set(b.id, (tel = new Telemetry()));
      const lm = this.lastTelemetryT.get(b.id);
      if (lm === undefined || t - lm >= 1 / kTelemetryHz) {
        tel.push(t, b);
        this.lastTelemetryT.set(b.id, t);
        tel.trim(t - kTelemetryMinutes * 60);
      }
    }
    for (const id of [...this.tracks.keys()]) {
      if (!live.has(id)) {
        this.tracks.delete(id);
        this.telemetry.delete(id);
        this.lastTrackT.delete(id);
        this.lastTelemetryT.delete(id);
      }
    }
  }

  boat(id: number): BoatState | undefined {
    return this.state?.boats.find((b) => b.id === id);
  }

  log(e: Omit<LoggedEvent, "wall">): void {
    const entry = { wall: new Date(), ...e };
    this.events.push(entry);
    if (this.events.length > kMaxEvents) this.events.splice(0, this.events.length - kMaxEvents);
    for (const l of this.eventListeners) l(entry);
  }

  onEvent(e: WireEvent): void {
    // A console that (re)connects gets the server's event log so far: an
    // event it already shows is not shown twice.
    const key = `${e.seq}|${e.simTimeS}|${e.who}|${e.what}|${e.newValue}`;
    if (this.seenEvents.has(key)) return;
    this.seenEvents.add(key);
    if (this.seenEvents.size > 4 * kMaxEvents) {
      const first = this.seenEvents.values().next().value;
      if (first !== undefined) this.seenEvents.delete(first);
    }
    this.log({ simTime: e.simTimeS, who: e.who, what: e.what, oldValue: e.oldValue, newValue: e.newValue, kind: "event" });
  }

  subscribe(fn: () => void): void {
    this.listeners.add(fn);
  }

  subscribeEvents(fn: (e: LoggedEvent) => void): void {
    this.eventListeners.add(fn);
  }

  resetHistory(): void {
    this.tracks.clear();
    this.telemetry.clear();
    this.lastTrackT.clear();
    this.lastTelemetryT.clear();
  }
}
