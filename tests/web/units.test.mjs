// The units toggle (issue 13, Deliver 5) in a real browser against the real
// server: kn <-> m/s and m <-> nm in the header change the wind form, the
// boats table, the map's labels, scale bar and range-and-bearing readout;
// the choice survives a reload (localStorage); and the wind form still
// round-trips exactly in either unit (a field nobody touched sends the
// server's own value back; a typed m/s value arrives as typed).
import assert from "node:assert/strict";
import { after, before, test } from "node:test";
import { TestServer, kToken, launchBrowser, openConsole, screenshot, testScenario } from "./harness.mjs";

let server;
let browser;

before(async () => {
  server = await new TestServer("units", { scenario: testScenario(), timeScale: 2 }).start();
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

const wind = async () => (await server.fresh()).environment.wind;

test("speeds and distances in the chosen units, remembered, and the wind form exact in both", async () => {
  await server.instructor("wind", "--speed-mps", "5", "--gust-mps", "1", "--from", "270");
  const page = await openConsole(browser, server, kToken);
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  const speed = page.getByTestId("wind-speed");
  await page.waitForFunction(() => document.querySelector('[data-testid="wind-speed"]').value === "9.7", null, { timeout: 10000 });
  assert.equal(await page.getByTestId("wind-gust").inputValue(), "1.9");
  assert.equal(await page.getByTestId("boats-speed-unit").textContent(), "kn");

  await page.getByTestId("units-speed").selectOption("m/s");
  assert.equal(await speed.inputValue(), "5.0");
  assert.equal(await page.getByTestId("wind-gust").inputValue(), "1.0");
  assert.equal(await page.locator('[data-testid="wind"] .unit').first().textContent(), "m/s");
  assert.equal(await page.getByTestId("boats-speed-unit").textContent(), "m/s");
  await page.locator(".map-label.boat", { hasText: /red [\d.]+ m\/s/ }).waitFor({ timeout: 10000 });

  // Only the speed typed (in m/s): it arrives as typed, the gusts exactly as they were.
  await speed.fill("7.5");
  await page.getByTestId("wind-apply").click();
  await page.getByTestId("wind-status").getByText("✓ wind applied").waitFor({ timeout: 10000 });
  let w = await wind();
  assert.equal(w.speed_mps, 7.5);
  assert.equal(w.gust_mps, 1.0);

  // Distances in nautical miles: the scale bar and the range-and-bearing readout.
  await page.getByTestId("units-distance").selectOption("nm");
  await page.waitForFunction(() => / nm$/.test(document.querySelector('[data-testid="map"]').dataset.scale ?? ""), null, { timeout: 10000 });
  await page.getByTestId("map-ruler").click();
  const box = await page.locator(".map-canvas").boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 80, box.y + box.height / 2, { steps: 4 });
  await page.mouse.up();
  assert.match(await page.getByTestId("map-readout").textContent(), /^range [\d.]+ nm · bearing 090°$/);
  await page.keyboard.press("Escape");
  await screenshot(page, "units-si-nm");

  // A reload keeps the choice.
  await page.reload();
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  assert.equal(await page.getByTestId("units-speed").inputValue(), "m/s");
  assert.equal(await page.getByTestId("units-distance").inputValue(), "nm");
  await page.waitForFunction(() => document.querySelector('[data-testid="wind-speed"]').value === "7.5", null, { timeout: 10000 });

  // Back to knots: the untouched form applied sends 7.5 and 1.0 m/s exactly (not 14.6 kn / 1.9 kn back).
  await page.getByTestId("units-speed").selectOption("kn");
  assert.equal(await speed.inputValue(), "14.6");
  await page.getByTestId("wind-from").fill("280");
  await page.getByTestId("wind-apply").click();
  await page.getByTestId("wind-status").getByText("✓ wind applied").waitFor({ timeout: 10000 });
  w = await wind();
  assert.equal(w.from_deg, 280);
  assert.equal(w.speed_mps, 7.5);
  assert.equal(w.gust_mps, 1.0);
  assert.deepEqual(page.problems, []);
  await page.close();
});
