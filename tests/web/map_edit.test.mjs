// Map interaction of the instructor's station (issue 13) in a real browser
// against the real server: a buoy placed with a right click and one dragged
// to a new spot (the server's course and its floating buoys follow), a
// boat's reset pose set from the map (Reset to spawn then returns it there),
// and the live world saved as a scenario from the Session panel. Every check
// reads the server's own State (coxswain-instructor) or its file.
import assert from "node:assert/strict";
import { existsSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { TestServer, boatIn, kToken, launchBrowser, mapView, openConsole, screenshot, testScenario } from "./harness.mjs";

let server;
let browser;

before(async () => {
  server = await new TestServer("map-edit", { scenario: testScenario(), timeScale: 2 }).start();
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

/// The page coordinates of a world point on the map, from the geometry the
/// map last drew (its canvas's centre and scale; east right, north up).
async function pagePoint(page, xM, yM) {
  return (await mapView(page)).toPage(xM, yM);
}

/// A world point near (xM, yM) where the map's canvas itself is under the
/// pointer (not a label or the map's bar): moved east 15 m at a time.
async function freePoint(page, xM, yM) {
  for (let k = 0; k < 20; k++) {
    const p = await pagePoint(page, xM + 15 * k, yM);
    const onCanvas = await page.evaluate(([x, y]) => document.elementFromPoint(x, y)?.classList.contains("map-canvas") ?? false, [p.x, p.y]);
    if (onCanvas) return { ...p, xM: xM + 15 * k, yM };
  }
  throw new Error(`no free spot on the map near ${xM}, ${yM}`);
}

async function openLive(name) {
  const page = await openConsole(browser, server, kToken, name);
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  // The corridor has arrived (the map frames it once).
  await page.waitForFunction(() => Number(document.querySelector(".map-canvas")?.dataset.buoys ?? 0) >= 40, null, { timeout: 20000 });
  return page;
}

test("a buoy placed with a right click and one dragged: the server's course and floating buoys follow", async () => {
  const page = await openLive("ines");
  const before = await server.until((s) => !!s.course, "a State with the course");  // sent once a second
  assert.equal(before.course.buoys.length, 40);
  // Place a starboard buoy at an empty spot west of the corridor.
  const spot = await freePoint(page, -150, 100);
  await page.mouse.click(spot.x, spot.y, { button: "right" });
  await page.getByTestId("map-buoy-starboard").click();
  const added = await server.until((s) => (s.course?.buoys?.length ?? 0) === 41, "a 41st buoy");
  const b = added.course.buoys[40];
  assert.equal(b.side, "BUOY_STARBOARD");
  assert.ok(Math.abs(b.x_m - spot.xM) < 2 && Math.abs(b.y_m - spot.yM) < 2, `placed at ${b.x_m}, ${b.y_m}`);
  // Drag P10 (a port buoy of the corridor, clear of the boats and their labels) 20 m west.
  const i10 = before.course.buoys.findIndex((x) => x.name === "P10");
  const p1 = before.course.buoys[i10];
  await page.locator(".map-info", { hasText: "41 buoys" }).waitFor({ timeout: 10000 });
  const from = await pagePoint(page, p1.x_m, p1.y_m);
  const to = await pagePoint(page, p1.x_m - 20, p1.y_m);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move((from.x + to.x) / 2, from.y, { steps: 4 });
  await page.mouse.move(to.x, to.y, { steps: 4 });
  await page.mouse.up();
  const moved = await server.until((s) => s.course?.buoys?.[i10] && Math.abs((s.course.buoys[i10].x_m ?? 0) - (p1.x_m - 20)) < 2,
                                   "P10 moved 20 m west");
  assert.equal(moved.course.buoys[i10].name, "P10");
  assert.equal(moved.course.buoys.length, 41);
  assert.ok(Math.abs(moved.course.buoys[i10].y_m - p1.y_m) < 2);
  // Its floating body is moored there (the channels draw State.buoys).
  const live = await server.until((s) => Math.abs((s.buoys?.[i10]?.position_m?.x ?? 0) - (p1.x_m - 20)) < 1.5, "P10 floating there");
  assert.ok(Math.abs((live.buoys[i10].position_m.y ?? 0) - p1.y_m) < 1.5);
  // The panning did not happen: the drag moved the buoy, not the map.
  const again = await pagePoint(page, p1.x_m, p1.y_m);
  assert.ok(Math.abs(again.x - from.x) < 2 && Math.abs(again.y - from.y) < 2, "the map panned during a buoy drag");
  await page.getByText(/buoy moved/).first().waitFor({ timeout: 10000 });
  await screenshot(page, "map-buoys");
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("a boat's reset pose set from the map: shown there, and Reset to spawn returns the boat to it", async () => {
  const page = await openLive("ines");
  await page.locator('[data-testid="boats-table"] tr[data-boat-id]', { hasText: "red" }).click();
  const spot = await freePoint(page, -150, 150);
  await page.mouse.click(spot.x, spot.y, { button: "right" });
  await page.getByTestId("map-reset-pose").click();
  await page.getByTestId("map-reset-heading").fill("90");
  await page.getByTestId("map-reset-set").click();
  const set = await server.until((s) => Math.abs((boatIn(s, "red").reset_pose?.heading_deg ?? 0) - 90) < 1e-9, "red's reset pose at 90°");
  const rp = boatIn(set, "red").reset_pose;
  assert.ok(Math.abs(rp.x_m - spot.xM) < 2 && Math.abs(rp.y_m - spot.yM) < 2, `reset pose at ${rp.x_m}, ${rp.y_m}`);
  // The map draws it (for the selected boat) where the server has it.
  await page.waitForFunction((k) => document.querySelector('[data-testid="map"]').dataset.resetPose === k,
                             `${rp.x_m.toFixed(1)},${rp.y_m.toFixed(1)},90`, { timeout: 10000 });
  // red stays where it was (idling along near the origin)...
  const at = (st) => [boatIn(st, "red").position_m?.x ?? 0, boatIn(st, "red").position_m?.y ?? 0];
  assert.ok(Math.hypot(at(set)[0] - spot.xM, at(set)[1] - spot.yM) > 50, `red at ${at(set)}`);
  // ...until it is reset: then it is there, heading east.
  await page.getByTestId("boat-reset").click();
  // The pose places the centre of mass; the hull origin (the transom) is a few metres aft.
  const reset = await server.until((s) => Math.hypot(at(s)[0] - spot.xM, at(s)[1] - spot.yM) < 5, "red reset to its new pose");
  assert.ok(Math.abs(boatIn(reset, "red").heading_deg - 90) < 3);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("the live world saved as a scenario from the Session panel; the same name again is refused", async () => {
  const page = await openLive("ines");
  await page.getByTestId("save-scenario-name").fill("from the console");
  await page.getByTestId("save-scenario-apply").click();
  await page.getByText(/✓ saved .*from the console\.json/).waitFor({ timeout: 10000 });
  const file = join(server.dir, "scenarios", "from the console.json");
  assert.ok(existsSync(file), `${file} written`);
  const saved = JSON.parse(readFileSync(file, "utf8"));
  assert.deepEqual(saved.boats.map((b) => b.name).sort(), ["blue", "red"]);
  assert.equal(saved.traffic[0].name, "ferry");
  assert.ok(saved.course.buoys.length >= 40);
  // Again without "replace": refused with the reason, the file untouched.
  const text = readFileSync(file, "utf8");
  await page.getByTestId("save-scenario-apply").click();
  await page.getByText(/exists; overwrite it or choose another name/).first().waitFor({ timeout: 10000 });
  assert.equal(readFileSync(file, "utf8"), text);
  // A name with a path separator: refused naming it.
  await page.getByTestId("save-scenario-name").fill("up/down");
  await page.getByTestId("save-scenario-apply").click();
  await page.getByText(/must not contain a path separator/).first().waitFor({ timeout: 10000 });
  // Loaded back by its bare name from the Scenario form.
  await page.getByTestId("scenario-path").fill("from the console");
  await page.getByTestId("scenario-apply").click();
  await page.getByText(/load from the console applied/).first().waitFor({ timeout: 10000 });
  await screenshot(page, "save-scenario");
  await page.close();
});
