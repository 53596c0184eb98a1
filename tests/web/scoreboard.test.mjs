// The scoreboard in a real browser against the real server: the instructor
// starts the slalom from the console for red, the real coxswain-helm's
// autopilot drives it, and the scoreboard counts the gates up to a finished
// run while the gates on the map turn green; blue, stopped without passing
// a gate, shows its gates missed (red on the map) and a lower score.
import assert from "node:assert/strict";
import { spawn } from "node:child_process";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { TestServer, bin, launchBrowser, openConsole, screenshot, source } from "./harness.mjs";

const kSlalom = "0,70:-20,100:0,130:-20,160:0,190:-20,220:0,250:-20,280:-20,330";
let server;
let browser;

before(async () => {
  const scenario = JSON.parse(readFileSync(join(source, "deploy", "scenarios", "seed000_drills.json"), "utf8"));
  server = await new TestServer("scoreboard", { scenario, timeScale: 4 }).start();
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

/// coxswain-helm on autopilot for at most `seconds` wall seconds: the process and its exit.
function helm(identity, boat, waypoints, seconds) {
  const proc = spawn(join(bin, "client", "coxswain-helm"),
    // 8 kn: the slalom at the boat's physical turning circle (issue 10) without touching a buoy.
    ["-q", "-p", String(server.port), "-i", identity, "-b", boat, "--speed", "8", "--arrive", "6",
     "--duration", String(seconds), "--autopilot", waypoints], { stdio: "ignore" });
  return { proc, exited: new Promise((r) => proc.once("exit", r)) };
}

test("a drill started from the console is scored live and its gates turn green on the map", async () => {
  const page = await openConsole(browser, server, "web-test-token");
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  // The scenario's drills reach the picker with the course.
  await page.locator('[data-testid="drill-select"] option[value="slalom"]').waitFor({ state: "attached", timeout: 20000 });
  await page.getByTestId("drill-select").selectOption("slalom");
  await page.locator('[data-testid="drill-boat"] option', { hasText: "red" }).waitFor({ state: "attached" });
  await page.getByTestId("drill-boat").selectOption({ label: "red" });
  await page.getByTestId("drill-start").click();
  await page.getByTestId("drill-status").getByText("applied").waitFor({ timeout: 10000 });
  await page.getByTestId("drill-boat").selectOption({ label: "blue" });
  await page.getByTestId("drill-start").click();
  const red = page.locator('tr.drill-row[data-boat="red"][data-drill="slalom"]');
  await red.waitFor({ timeout: 10000 });
  assert.equal(await red.getAttribute("data-status"), "ready");

  // Select red on the map: its slalom's seven gates are drawn, the first is next.
  await page.locator(".map-label.boat", { hasText: "red" }).dispatchEvent("click");  // the labels may overlap
  await page.waitForFunction(() => document.querySelector('[data-testid="map"]').dataset.gates?.split(",").length === 7,
                             null, { timeout: 10000 });
  // Long enough on a loaded machine (the sim may run slower than 4x); it stops at the last waypoint.
  const drive = helm("alice", "red", kSlalom, 75);
  // Mid-run: some gates green already, the drill running.
  await page.waitForFunction(() => (document.querySelector('[data-testid="map"]').dataset.gates ?? "").startsWith("passed,passed"),
                             null, { timeout: 60000 });
  assert.equal(await red.getAttribute("data-status"), "running");
  await screenshot(page, "scoreboard-running");
  await page.waitForFunction(() => document.querySelector('tr.drill-row[data-boat="red"]')?.dataset.status === "finished",
                             null, { timeout: 90000 });
  assert.equal(await red.getByTestId("gates-passed").textContent(), "7/7");
  const gates = await page.evaluate(() => document.querySelector('[data-testid="map"]').dataset.gates);
  assert.equal(gates, "passed,passed,passed,passed,passed,passed,passed");
  // A clean run: every penalty that marks a fault is zero; what is left is
  // time over par and the autopilot's helm reversals, which depend on how the
  // loaded machine paces the helm (sim-timed scoring, wall-timed autopilot).
  const redScore = Number(await red.getAttribute("data-score"));
  const scored = (await server.fresh()).scoreboard.find((d) => d.boat_name === "red" && d.drill === "slalom");
  const points = Object.fromEntries((scored.breakdown ?? []).map((l) => [l.what, l.points ?? 0]));
  for (const fault of ["gates missed", "wrong way", "speed faults", "buoy contacts", "boat contacts", "corridor exits"]) {
    assert.equal(points[fault] ?? 0, 0, `red's ${fault}: ${JSON.stringify(scored.breakdown)}`);
  }
  // The score is 100 % less its breakdown, and the page shows the server's figure.
  const off = Object.values(points).reduce((a, b) => a + b, 0);
  assert.ok(Math.abs(scored.total_pct - (100 - off)) < 1e-6, `${scored.total_pct} vs 100 - ${off}`);
  assert.equal(redScore.toFixed(1), scored.total_pct.toFixed(1));
  assert.ok(redScore > 80, `red scored ${redScore}: ${JSON.stringify(scored.breakdown)}`);

  // Blue never went: stop it; its gates are missed and it scores lower.
  await page.getByTestId("drill-boat").selectOption({ label: "blue" });
  await page.getByTestId("drill-stop").click();
  const blue = page.locator('tr.drill-row[data-boat="blue"][data-drill="slalom"]');
  await page.waitForFunction(() => document.querySelector('tr.drill-row[data-boat="blue"]')?.dataset.status === "stopped",
                             null, { timeout: 10000 });
  assert.equal(await blue.getByTestId("gates-passed").textContent(), "0/7");
  assert.ok(Number(await blue.getAttribute("data-score")) < redScore - 50);
  await page.locator(".map-label.boat", { hasText: "blue" }).dispatchEvent("click");  // the labels may overlap
  await page.waitForFunction(() => document.querySelector('[data-testid="map"]').dataset.gates?.split(",").every((g) => g === "missed"),
                             null, { timeout: 10000 });
  // A row opens the breakdown of its score.
  await blue.click();
  await page.getByTestId("score-detail").getByText("gates missed").waitFor({ timeout: 5000 });
  // The server agrees with what the console shows.
  const st = await server.fresh();
  const entry = st.scoreboard.find((d) => d.boat_name === "red");
  assert.equal(entry.gates_passed, 7);
  await page.locator(".map-label.boat", { hasText: "red" }).dispatchEvent("click");  // the labels may overlap
  await screenshot(page, "scoreboard");
  assert.deepEqual(page.problems, []);
  await page.close();
  // The autopilot idles after its last waypoint; end it.
  drive.proc.kill("SIGTERM");
  await drive.exited;
});
