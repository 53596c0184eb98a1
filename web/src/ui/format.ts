// Number formats and units shared by the views.

export const kMpsToKn = 3600 / 1852;

export function fmt(x: number | undefined, digits: number): string {
  if (x === undefined || !Number.isFinite(x)) return "—";
  return x.toFixed(digits);
}

/// Degrees in 0..360 with three digits, as a helmsman reads a compass.
export function bearing(deg: number | undefined): string {
  if (deg === undefined || !Number.isFinite(deg)) return "—";
  const d = ((Math.round(deg) % 360) + 360) % 360;
  return `${String(d).padStart(3, "0")}°`;
}

/// Sim time as h:mm:ss.
export function clock(s: number | undefined): string {
  if (s === undefined || !Number.isFinite(s)) return "—";
  const t = Math.max(0, Math.floor(s));
  const h = Math.floor(t / 3600);
  const m = Math.floor((t % 3600) / 60);
  const sec = t % 60;
  return `${h}:${String(m).padStart(2, "0")}:${String(sec).padStart(2, "0")}`;
}

const kPalette = [[230, 57, 70], [69, 123, 157], [255, 183, 3], [42, 157, 143], [181, 101, 216],
                  [244, 132, 95], [131, 197, 190], [239, 71, 111]];

/// Boats named after a colour are drawn in it.
const kNamed: Record<string, number[]> = {
  red: [230, 57, 70], blue: [69, 123, 157], yellow: [255, 183, 3], green: [42, 157, 143],
  purple: [181, 101, 216], orange: [244, 132, 95], white: [230, 230, 230], black: [90, 90, 90],
};

/// A stable colour per boat name: the same boat keeps its colour across
/// scenario loads and server restarts (never by id or by order).
export function boatColour(name: string, alpha: number): string {
  const key = name.trim().toLowerCase();
  let rgb = kNamed[key];
  if (!rgb) {
    let h = 2166136261;  // FNV-1a
    for (let i = 0; i < key.length; i++) h = Math.imul(h ^ key.charCodeAt(i), 16777619) >>> 0;
    rgb = kPalette[h % kPalette.length];
  }
  const [r, g, b] = rgb;
  return `rgba(${r},${g},${b},${alpha})`;
}

export function bytes(n: number): string {
  if (n < 1024) return `${n} B`;
  if (n < 1024 * 1024) return `${(n / 1024).toFixed(1)} KiB`;
  if (n < 1024 * 1024 * 1024) return `${(n / 1024 / 1024).toFixed(1)} MiB`;
  return `${(n / 1024 / 1024 / 1024).toFixed(2)} GiB`;
}
