// What the instructor watches: a trainee's boat under way with its
// telemetry table and plots, the motion platform's pose and six actuator
// bars, and the live video of a real visual channel (coxswain-channel
// rendering with OSMesa, its JPEGs relayed by the server to the page).
import assert from "node:assert/strict";
import { spawn } from "node:child_process";
import { openSync } from "node:fs";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { TestServer, bin, kToken, launchBrowser, openConsole, output, screenshot } from "./harness.mjs";

let server;
let browser;
let page;
const children = [];

function start(name, exe, args) {
  const log = openSync(join(output, `telemetry-${name}.log`), "w");
  const p = spawn(exe, args, { stdio: ["ignore", log, log] });
  children.push(p);
  return p;
}

before(async () => {
  server = await new TestServer("telemetry", {
    timeScale: 1,
    config: { motion: { name: "bay-1", boat: "red", udp: { enabled: false } } },
  }).start();
  // A trainee drives red round a box with the autopilot.
  start("helm", join(bin, "client", "coxswain-helm"), [
    "--port", String(server.port), "--boat", "red", "--identity", "tina@helm1",
    "--autopilot", "0,150:80,150:80,0:0,0", "--loop", "--speed", "18", "--quiet"]);
  browser = await launchBrowser();
  page = await openConsole(browser, server, kToken);
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
});

after(async () => {
  for (const c of children) c.kill("SIGTERM");
  await browser?.close();
  await server?.stop();
});

test("the boats table and plots show the trainee's boat under way", async () => {
  await page.locator(".map-label.boat", { hasText: "red" }).click();
  await page.getByTestId("boat-detail-title").filter({ hasText: "tina@helm1" }).waitFor({ timeout: 20000 });
  // Under way: the table shows knots and rpm climbing.
  // The speed column of red's row (knots, the default unit) as the table shows it.
  const redRow = page.getByTestId("boats-table").locator("tbody tr", { hasText: "red" });
  await page.getByTestId("boats-speed-unit").filter({ hasText: "kn" }).waitFor();
  await page.waitForFunction(() => {
    const tr = [...document.querySelectorAll("[data-testid=boats-table] tbody tr")].find((r) => r.cells[1]?.textContent === "red");
    return Number(tr?.cells[3]?.textContent ?? 0) > 8;
  }, null, { timeout: 60000 });
  const row = await redRow.textContent();
  assert.match(row, /tina@helm1/);
  assert.equal(await page.getByTestId("boat-plots").locator("canvas").count() >= 5, true);
  // The boat planes within seconds; the plots keep a few samples a second, so wait for them.
  await page.waitForFunction(() => Number(document.querySelector("[data-testid=boat-plots]")?.dataset.samples ?? 0) > 10,
                             null, { timeout: 30000 }).catch(() => {});
  const samples = Number(await page.getByTestId("boat-plots").getAttribute("data-samples"));
  // The speed plot's legend shows red's newest speed: under way, as in the table.
  const legend = page.getByTestId("boat-plots").locator(".u-series", { hasText: "speed kn" }).locator(".u-value");
  const plotted = Number(await legend.first().textContent());
  assert.ok(plotted > 5, `the speed plot's newest value ${plotted} kn`);
  assert.ok(samples > 10, `${samples} telemetry samples`);
});

test("the platform panel shows the pose and six actuator bars inside their stroke", async () => {
  await page.getByTestId("platform-head").filter({ hasText: "bay-1" }).waitFor({ timeout: 20000 });
  for (let i = 1; i <= 6; i++) {
    const f = Number(await page.getByTestId(`actuator-${i}`).getAttribute("data-fraction"));
    assert.ok(f > 0.05 && f < 0.95, `actuator ${i} at ${f} of its stroke`);
  }
  assert.match(await page.getByTestId("platform-pose").textContent(), /surge.*mm/);
});

test("the live video of a visual channel plays in the page", async () => {
  start("channel", join(bin, "client", "coxswain-channel"), [
    "--server", `127.0.0.1:${server.port}`, "--boat", "1", "--camera", "chase", "--size", "320x240",
    "--send-fps", "5", "--name", "red-chase"]);
  const sel = page.getByTestId("video-channel");
  await sel.locator("option[value='red-chase']").waitFor({ state: "attached", timeout: 60000 });
  await sel.selectOption("red-chase");
  await page.waitForFunction(() => {
    const img = document.querySelector("[data-testid=video-image]");
    return img && img.complete && img.naturalWidth === 320 && Number(img.dataset.sequence) > 1;
  }, null, { timeout: 60000 });
  assert.match(await page.getByTestId("video-info").textContent(), /320×240/);
  await screenshot(page, "console-telemetry-video");
  // Another camera on the same boat: the camera choice switches to its channel.
  start("channel-top", join(bin, "client", "coxswain-channel"), [
    "--server", `127.0.0.1:${server.port}`, "--boat", "1", "--camera", "top", "--size", "160x120",
    "--send-fps", "5", "--name", "red-top"]);
  await sel.locator("option[value='red-top']").waitFor({ state: "attached", timeout: 60000 });
  await page.getByTestId("video-camera").selectOption("top");
  await page.waitForFunction(() => {
    const img = document.querySelector("[data-testid=video-image]");
    return img && img.complete && img.naturalWidth === 160;
  }, null, { timeout: 60000 });
  assert.equal(await sel.inputValue(), "red-top");
  // Enlarged over the window, closed by Esc.
  await page.getByTestId("video-enlarge").click();
  const big = await page.getByTestId("video-image").boundingBox();
  const vp = page.viewportSize();
  assert.ok(big.width > 0.8 * vp.width && big.height > 0.7 * vp.height, `enlarged ${big.width}x${big.height}`);
  await screenshot(page, "console-video-enlarged");
  await page.keyboard.press("Escape");
  assert.ok((await page.getByTestId("video-image").boundingBox()).width < 0.5 * vp.width);
});
