// The console's display units, chosen in the header and remembered in this
// browser (localStorage): speeds in knots or m/s, distances in metres or
// nautical miles. Only what is shown changes: the wire is always SI, and a
// form field nobody touched still sends the server's exact value (dom.ts
// showExact / readExact), whatever unit it is shown in.
import { fmt, kMpsToKn } from "./format.ts";

export type SpeedUnit = "kn" | "m/s";
export type DistanceUnit = "m" | "nm";
const kKey = "cox.units";
export const kMetresPerNm = 1852;

class Units {
  speed: SpeedUnit = "kn";
  distance: DistanceUnit = "m";
  private listeners: ((was: { speed: SpeedUnit; distance: DistanceUnit }) => void)[] = [];

  constructor() {
    try {
      const saved = JSON.parse(localStorage.getItem(kKey) ?? "{}");
      if (saved.speed === "kn" || saved.speed === "m/s") this.speed = saved.speed;
      if (saved.distance === "m" || saved.distance === "nm") this.distance = saved.distance;
    } catch {
      // No storage (or junk in it): the defaults.
    }
  }

  set(speed: SpeedUnit, distance: DistanceUnit): void {
    const was = { speed: this.speed, distance: this.distance };
    if (was.speed === speed && was.distance === distance) return;
    this.speed = speed;
    this.distance = distance;
    try { localStorage.setItem(kKey, JSON.stringify({ speed, distance })); } catch { /* private mode */ }
    for (const f of this.listeners) f(was);
  }

  /// Called after every change with the units before it.
  onChange(f: (was: { speed: SpeedUnit; distance: DistanceUnit }) => void): void {
    this.listeners.push(f);
  }

  /// m/s -> the shown speed unit, and back.
  fromMps(v: number, unit: SpeedUnit = this.speed): number { return unit === "kn" ? v * kMpsToKn : v; }
  toMps(v: number, unit: SpeedUnit = this.speed): number { return unit === "kn" ? v / kMpsToKn : v; }
  /// Knots (what BoatState carries) -> the shown unit.
  fromKn(kn: number): number { return this.speed === "kn" ? kn : kn / kMpsToKn; }

  /// "12.3 kn" / "6.3 m/s".
  speedText(mps: number | undefined, digits = 1): string {
    return mps === undefined ? "—" : `${fmt(this.fromMps(mps), digits)} ${this.speed}`;
  }

  /// A distance for a readout: metres (nm beyond 1 nm), or nautical miles.
  distanceText(m: number): string {
    if (this.distance === "nm") return `${fmt(m / kMetresPerNm, m < kMetresPerNm ? 3 : 2)} nm`;
    return m < kMetresPerNm ? `${fmt(m, m < 10 ? 1 : 0)} m` : `${fmt(m / kMetresPerNm, 2)} nm (${fmt(m, 0)} m)`;
  }
}

export const units = new Units();
