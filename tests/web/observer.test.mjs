// Without the token the console is an observer's: it shows everything live
// and can change nothing — its controls are disabled, and a command forced
// through its disabled form is refused by the server and changes nothing. A
// wrong token is refused with a clear message.
import assert from "node:assert/strict";
import { after, before, test } from "node:test";
import { TestServer, drawnSimTime, launchBrowser, openConsole, screenshot, waitDrawn } from "./harness.mjs";

let server;
let browser;

before(async () => {
  server = await new TestServer("observer").start();
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

test("an observer sees the boats but every control is disabled", async () => {
  const page = await openConsole(browser, server, null, "olga");
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  assert.equal(await page.getByTestId("role").textContent(), "observer");
  await page.getByTestId("observer-note").waitFor({ state: "visible" });
  for (const name of ["red", "blue"]) await page.locator(".map-label.boat", { hasText: name }).waitFor({ timeout: 20000 });
  for (const id of ["wind-apply", "sea-apply", "shadow-apply", "current-apply", "time-apply", "spawn-apply",
                    "traffic-apply", "scenario-apply", "session-pause", "boat-reset", "boat-remove",
                    "record-start", "record-stop"]) {
    assert.equal(await page.getByTestId(id).isDisabled(), true, `${id} should be disabled for an observer`);
  }
  assert.equal(await page.getByTestId("wind-speed").isDisabled(), true);
  // Telemetry still flows: the sim clock advances.
  await waitDrawn(page, (await drawnSimTime(page)) + 1);  // the map draws ever newer States
  await screenshot(page, "console-observer");
  await page.close();
});

test("a command forced through an observer's connection is refused and changes nothing", async () => {
  const page = await openConsole(browser, server, null, "mallory");
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  const before = (await server.state()).environment.wind;
  // Force the disabled wind form open (as at the browser's devtools) and send it.
  const wind = page.getByTestId("wind");
  assert.equal(await page.getByTestId("wind-apply").isDisabled(), true);
  await wind.evaluate((fs) => {
    fs.disabled = false;
    for (const e of fs.querySelectorAll("input, select, button")) e.disabled = false;
  });
  await page.getByTestId("wind-speed").fill("48");
  await page.getByTestId("wind-from").fill("10");
  await page.getByTestId("wind-apply").click();
  // The server's refusal on the screen: ERROR_UNAUTHORISED reads "not allowed".
  const status = page.getByTestId("wind-status");
  await status.filter({ hasText: "✗" }).waitFor({ timeout: 10000 });
  assert.match(await status.textContent(), /^✗ not allowed: .*(instructor|observer|role)/i);
  await page.getByTestId("toast-refused").filter({ hasText: "not allowed" }).first().waitFor({ timeout: 5000 });
  const now = (await server.fresh()).environment.wind;
  assert.equal(now.speed_mps, before.speed_mps);
  assert.equal(now.from_deg, before.from_deg);
  // The connection stays up: a read-only client that misbehaves is told, not dropped.
  await page.waitForTimeout(500);
  assert.equal(await page.getByTestId("link-status").textContent(), "live");
  await page.close();
});

test("a wrong token is refused with a clear message and the console stays closed", async () => {
  const page = await openConsole(browser, server, "not-the-token", "eve");
  const msg = page.getByTestId("login-message");
  await msg.filter({ hasText: "refused" }).waitFor({ timeout: 20000 });
  assert.match(await msg.textContent(), /token/i);
  assert.equal(await page.getByTestId("console").isVisible(), false);
  await screenshot(page, "console-bad-token");
  await page.close();
});
