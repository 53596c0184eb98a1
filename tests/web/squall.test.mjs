// A squall line arriving (issue 13, Deliver 5) in a real browser against the
// real server: the Squall preset sends a front that reaches the boats in a
// minute; the server's State carries it, the map draws the line moving the
// way it comes (from 60° right of the wind) at its speed, the form says when
// it arrives, and Clear squall takes it away.
import assert from "node:assert/strict";
import { after, before, test } from "node:test";
import { TestServer, kToken, launchBrowser, openConsole, screenshot, testScenario } from "./harness.mjs";

let server;
let browser;

before(async () => {
  server = await new TestServer("squall", { scenario: testScenario(), timeScale: 2 }).start();
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

const line = (page) => page.evaluate(() => document.querySelector('[data-testid="map"]').dataset.squall ?? "");

test("the Squall preset: a front on its way, drawn moving on the map, and cleared", async () => {
  await server.instructor("wind", "--speed", "10", "--from", "240");
  const page = await openConsole(browser, server, kToken);
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  await page.waitForFunction(() => document.querySelector('[data-testid="wind-from"]').value === "240", null, { timeout: 10000 });
  assert.equal(await line(page), "");
  await page.getByTestId("preset-squall").click();
  const s = await server.until((x) => !!x.environment.squall, "a squall line in the State");
  const f = s.environment.squall;
  assert.equal(f.from_deg, 300);
  assert.ok(Math.abs(f.speed_mps - 15 * 1852 / 3600) < 1e-9, `front speed ${f.speed_mps}`);
  assert.ok(Math.abs(f.wind.speed_mps - 35 * 1852 / 3600) < 1e-9);
  assert.ok(f.pass_s > s.sim_time_s + 30 && f.pass_s <= s.sim_time_s + 60, `passes at ${f.pass_s}, now ${s.sim_time_s}`);
  // The wind ahead of it is still the old wind.
  assert.ok(Math.abs(s.environment.wind.speed_mps - 10 * 1852 / 3600) < 1e-9);
  await page.getByTestId("squall-info").getByText(/reaches the boats in \d+ s/).waitFor({ timeout: 10000 });
  // The line on the map moves toward 120° (it comes from 300°) at the front's speed.
  await page.waitForFunction(() => !!document.querySelector('[data-testid="map"]').dataset.squall, null, { timeout: 10000 });
  const [x0, y0] = (await line(page)).split(",").map(Number);
  const t0 = (await server.state()).sim_time_s;
  await server.afterSim(4);
  await page.waitForFunction((k) => document.querySelector('[data-testid="map"]').dataset.squall !== k, await line(page), { timeout: 10000 });
  const [x1, y1] = (await line(page)).split(",").map(Number);
  const t1 = (await server.state()).sim_time_s;
  const dx = x1 - x0, dy = y1 - y0;
  const moved = Math.hypot(dx, dy);
  assert.ok(moved > 5, `the line moved ${moved} m`);
  const toward = ((Math.atan2(dx, dy) * 180) / Math.PI + 360) % 360;
  assert.ok(Math.abs(toward - 120) < 2, `it moves toward ${toward}°`);
  // No faster than the front (the page draws at its own sim time, between the two reads).
  assert.ok(moved <= f.speed_mps * (t1 - t0) + 8, `moved ${moved} m in ${t1 - t0} s`);
  await screenshot(page, "squall-line");
  await page.getByTestId("squall-clear").click();
  await server.until((x) => !x.environment.squall, "the squall cleared");
  await page.waitForFunction(() => !document.querySelector('[data-testid="map"]').dataset.squall, null, { timeout: 10000 });
  await page.getByTestId("squall-info").getByText("No squall line.").waitFor({ timeout: 10000 });
  assert.deepEqual(page.problems, []);
  await page.close();
});
