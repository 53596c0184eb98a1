// The loop-health warning (issue 13, item 7) in a real browser: a server that
// cannot keep up with real time — 5,000 physics steps a second with one
// catch-up step per wake-up (the real physics_rate_hz and max_catchup_steps
// options) — falls behind, logs "fell behind", and the console's header
// turns amber with the warning in words.
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { after, before, test } from "node:test";
import { TestServer, kToken, launchBrowser, openConsole, screenshot, testScenario } from "./harness.mjs";

let browser;
const servers = [];

before(async () => { browser = await launchBrowser(); });
after(async () => {
  await browser?.close();
  for (const s of servers) await s.stop();
});

test("a server falling behind real time: the header warns in words, as the server logs it", async () => {
  const server = await new TestServer("loop-health", {
    scenario: testScenario(), timeScale: 1, config: { physics_rate_hz: 5000, max_catchup_steps: 1 },
  }).start();
  servers.push(server);
  const page = await openConsole(browser, server, kToken);
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  const health = page.getByTestId("loop-health");
  await health.getByText("⚠ server falling behind real time").waitFor({ timeout: 20000 });
  assert.match(await health.getAttribute("class"), /\bwarn\b/);
  assert.match(await health.getAttribute("title"), /resynced \d+ times/);
  // The State counts the resyncs the server logged.
  const s = await server.state();
  assert.ok(Number(s.loop.behind_events) > 0, `behind_events ${s.loop.behind_events}`);
  assert.match(readFileSync(server.log, "utf8"), /real-time loop fell behind/);
  await screenshot(page, "loop-health-warning");
  assert.deepEqual(page.problems, []);
  await page.close();
});
