// The drill gates on the map: the gates of the drill the selected boat runs
// (or ran last), each a line between its two ends with an arrow for the way
// through. Passed gates turn green, missed ones red, the next one is white,
// the rest grey. The map's root carries the statuses in data-gates (a
// browser test reads them; the canvas itself cannot be asked).
import type { Course, DrillDef, DrillScore, State } from "../gen/coxswain_pb.ts";
import { DrillStatus, GateStatus } from "../gen/coxswain_pb.ts";

/// The scoreboard entry the map shows for boat `id`: its running (or ready)
/// drill, else its latest; with no boat selected, the first entry.
export function entryFor(s: State, id: number): DrillScore | undefined {
  const mine = s.scoreboard.filter((e) => e.boatId === id);
  const live = mine.find((e) => e.status === DrillStatus.DRILL_RUNNING || e.status === DrillStatus.DRILL_READY);
  return live ?? mine[mine.length - 1] ?? (id ? undefined : s.scoreboard[0]);
}

export function drillDef(course: Course | null, name: string): DrillDef | undefined {
  return course?.drills.find((d) => d.name === name);
}

const kColour = {
  passed: "#2bd46b",
  missed: "#ff4040",
  next: "#ffffff",
  pending: "rgba(200,210,220,0.55)",
};

/// Draws the gates; returns their states as "passed,missed,next,pending,..." ("" = none drawn).
export function drawGates(g: CanvasRenderingContext2D, toScreen: (x: number, y: number) => [number, number],
                          course: Course | null, s: State, selected: number): string {
  const entry = entryFor(s, selected);
  const def = entry ? drillDef(course, entry.drill) : undefined;
  if (!entry || !def) return "";
  const states: string[] = [];
  def.gates.forEach((gate, i) => {
    const r = entry.gates[i];
    const st = r?.status === GateStatus.GATE_PASSED ? "passed"
      : r?.status === GateStatus.GATE_MISSED ? "missed"
      : i === entry.nextGate && entry.status <= DrillStatus.DRILL_RUNNING ? "next" : "pending";
    states.push(st);
    const [ax, ay] = toScreen(gate.a?.xM ?? 0, gate.a?.yM ?? 0);
    const [bx, by] = toScreen(gate.b?.xM ?? 0, gate.b?.yM ?? 0);
    g.strokeStyle = kColour[st as keyof typeof kColour];
    g.lineWidth = st === "next" ? 3 : 2;
    g.setLineDash(st === "pending" ? [6, 4] : []);
    g.beginPath();
    g.moveTo(ax, ay);
    g.lineTo(bx, by);
    g.stroke();
    g.setLineDash([]);
    // The way through: an arrow from the gate's middle along direction_deg (screen y grows south).
    const mx = (ax + bx) / 2, my = (ay + by) / 2;
    const d = (gate.directionDeg * Math.PI) / 180;
    const ux = Math.sin(d), uy = -Math.cos(d);
    const len = 14;
    g.beginPath();
    g.moveTo(mx, my);
    g.lineTo(mx + ux * len, my + uy * len);
    g.lineTo(mx + ux * len - (ux * 5 - uy * 4), my + uy * len - (uy * 5 + ux * 4));
    g.moveTo(mx + ux * len, my + uy * len);
    g.lineTo(mx + ux * len - (ux * 5 + uy * 4), my + uy * len - (uy * 5 - ux * 4));
    g.stroke();
    g.fillStyle = g.strokeStyle;
    g.font = "11px sans-serif";
    g.fillText(`${i + 1}`, mx + 4, my - 4);
  });
  return states.join(",");
}
