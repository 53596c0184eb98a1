// Trainee results in a real browser: two runs of a drill by alice are
// stored by the server (SQLite in its state folder), survive a server
// restart, and the console shows her history (table and trend plot), the
// leaderboard and a CSV export of them.
import assert from "node:assert/strict";
import { spawn } from "node:child_process";
import { existsSync } from "node:fs";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { TestServer, bin, launchBrowser, openConsole, screenshot } from "./harness.mjs";

const scenario = {
  name: "dash",
  environment: { wind: { speed_mps: 0, from_deg: 270 }, sea: { swell: [] } },
  boats: [{ name: "red", spawn: { x_m: 0, y_m: 0, heading_deg: 0 } }],
  course: { buoys: [{ name: "a", x_m: -10, y_m: 20 }, { name: "b", x_m: 10, y_m: 20 },
                    { name: "c", x_m: -10, y_m: 40 }, { name: "d", x_m: 10, y_m: 40 }] },
  exercise: { start: "dash", drills: [{ name: "dash", gates: [
    { between: ["a", "b"], direction_deg: 0 }, { between: ["c", "d"], direction_deg: 0 }] }] },
};
let server;
let browser;

before(async () => {
  server = await new TestServer("results", { scenario, timeScale: 4 }).start();
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

function helm(seconds) {
  const p = spawn(join(bin, "client", "coxswain-helm"),
    ["-q", "-p", String(server.port), "-i", "alice", "-b", "red", "--speed", "12", "--duration", String(seconds),
     "--autopilot", "0,80"], { stdio: "ignore" });
  return new Promise((r) => p.once("exit", r));
}

async function finished(attempt) {
  return server.until((s) => (s.scoreboard ?? []).some((d) => d.attempt === attempt && d.status === "DRILL_FINISHED"),
                      `attempt ${attempt} finished`, 60000);
}

test("results survive a server restart and the console shows history, trend, leaderboard and CSV", async () => {
  // Two runs of the dash (the scenario makes red ready as it loads).
  assert.equal(await helm(6), 0);
  await finished(1);
  await server.instructor("drill", "start", "dash", "--boat", "red");
  await server.instructor("reset", "red");
  assert.equal(await helm(6), 0);
  await finished(2);
  await new Promise((r) => setTimeout(r, 500));  // the results thread writes them
  await server.restart();
  assert.ok(existsSync(join(server.dir, "results.sqlite")), "no results.sqlite in the server's folder");

  const page = await openConsole(browser, server, "web-test-token");
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  await page.getByTestId("results-trainee").fill("alice");
  await page.getByTestId("results-trainee").dispatchEvent("change");
  const rows = page.locator('[data-testid="results-table"] tr.result-row[data-trainee="alice"][data-drill="dash"]');
  await page.waitForFunction(() => document.querySelectorAll('[data-testid="results-table"] tr.result-row').length === 2,
                             null, { timeout: 20000 });
  assert.equal(await rows.count(), 2);
  assert.match(await page.getByTestId("results-store").textContent(), /results\.sqlite/);
  // Her trend: two points.
  await page.waitForFunction(() => document.querySelector('[data-testid="results-trend"]').dataset.points === "2",
                             null, { timeout: 10000 });
  assert.equal(await page.getByTestId("results-trend").isVisible(), true);
  // The CSV has a header and both runs.
  const href = await page.getByTestId("results-csv").getAttribute("href");
  const csv = decodeURIComponent(href.replace(/^data:text\/csv;charset=utf-8,/, ""));
  const lines = csv.trim().split("\n");
  assert.equal(lines.length, 3, csv);
  assert.match(lines[0], /^id,finished,trainee,boat,boat_type,scenario,drill,attempt,status,total_pct/);
  assert.match(lines[1], /,alice,red,.*,dash,dash,2,finished,/);
  await screenshot(page, "results-history");
  // The leaderboard: her best run, once.
  await page.getByTestId("results-mode").selectOption("leaderboard");
  await page.waitForFunction(() => document.querySelectorAll('[data-testid="results-table"] tr.result-row').length === 1,
                             null, { timeout: 10000 });
  assert.deepEqual(page.problems, []);
  await page.close();
});
