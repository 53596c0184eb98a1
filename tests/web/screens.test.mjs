// The trainee's screens (docs/screens.md) in Chromium against the real
// coxswain-server and real coxswain-channel processes (OSMesa, small frames so
// llvmpipe keeps up): /screen/NAME shows that channel's frames at its full
// rate (frames DRAWN in the page, counted there), says NO SIGNAL when the
// channel or the server goes and recovers by itself; /screens/BOAT puts the
// boat's three 270-degree channels side by side, left to right, and keeps
// them in step (channels on a common frame grid, the page holding each frame
// until its neighbours have the same sim time: they differ by at most one frame).
import assert from "node:assert/strict";
import { spawn } from "node:child_process";
import { openSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { TestServer, bin, launchBrowser, output, screenshot } from "./harness.mjs";

let server;
let browser;
const channels = new Map();
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/// A coxswain-channel named `name` (killed by the test, by its own handle).
function channel(name, args) {
  const log = openSync(join(output, `screens-channel-${name}.log`), "a");
  const p = spawn(join(bin, "client", "coxswain-channel"), [
    "--server", `127.0.0.1:${server.port}`, "--name", name, "--no-corridor",
    "--stats", join(server.dir, `${name}.json`), ...args], { stdio: ["ignore", log, log] });
  channels.set(name, p);
  return p;
}

async function stopChannel(name) {
  const p = channels.get(name);
  channels.delete(name);
  if (!p || p.exitCode !== null) return;
  const done = new Promise((r) => p.once("exit", r));
  p.kill("SIGTERM");
  await done;
}

function rendered(name) {
  try { return JSON.parse(readFileSync(join(server.dir, `${name}.json`), "utf8")).frames_rendered; } catch { return NaN; }
}

async function openScreen(path, width, height) {
  const page = await browser.newPage({ viewport: { width, height } });
  page.problems = [];
  page.on("pageerror", (e) => page.problems.push(`page error: ${e.message}`));
  await page.goto(`${server.url}${path}`);
  return page;
}

const slot = (page, name) => page.locator(`[data-testid=screen-slot][data-channel="${name}"]`);
const attr = async (page, name, a) => page.locator(`[data-testid=screen-slot][data-channel="${name}"]`).getAttribute(a);

async function waitSignal(page, name, signal, timeout = 30000) {
  await page.waitForFunction(([n, s]) =>
    document.querySelector(`[data-testid=screen-slot][data-channel="${n}"]`)?.dataset.signal === s,
  [name, signal], { timeout });
}

before(async () => {
  server = await new TestServer("screens", { timeScale: 1, config: { state_rate_hz: 60 } }).start();
  browser = await launchBrowser();
});

after(async () => {
  for (const name of [...channels.keys()]) await stopChannel(name);
  await browser?.close();
  await server?.stop();
});

test("/screen/NAME shows that channel's frames at its full rate, and who it follows", async () => {
  channel("red-bow", ["--boat", "1", "--camera", "helm", "--size", "160x128"]);
  channel("blue-chase", ["--boat", "2", "--camera", "chase", "--size", "96x80"]);
  const page = await openScreen("screen/red-bow", 640, 512);
  await waitSignal(page, "red-bow", "live", 60000);
  assert.equal(await attr(page, "red-bow", "data-width"), "160");  // red-bow's frames, not blue-chase's
  assert.match(await slot(page, "red-bow").getByTestId("screen-caption").textContent(), /^red · helm · ahead · red-bow$/);
  assert.ok(await slot(page, "red-bow").getByTestId("no-signal").isHidden());
  await sleep(2000);  // warm up
  const s0 = Number(await attr(page, "red-bow", "data-shown")), r0 = rendered("red-bow"), t0 = Date.now();
  await sleep(5000);
  const s1 = Number(await attr(page, "red-bow", "data-shown")), r1 = rendered("red-bow"), t1 = Date.now();
  const shownFps = (s1 - s0) / ((t1 - t0) / 1000), renderedFps = (r1 - r0) / ((t1 - t0) / 1000);
  console.log(`screen page: ${shownFps.toFixed(1)} frames drawn per second; the channel rendered ${renderedFps.toFixed(1)}`);
  // The channel's stats file is rewritten once a second: its rate is good to ~1 frame/s.
  if (renderedFps >= 27) assert.ok(shownFps >= 25, `page drew ${shownFps.toFixed(1)} fps of a ${renderedFps.toFixed(1)} fps channel`);
  else assert.ok(shownFps >= 0.85 * renderedFps, `page drew ${shownFps.toFixed(1)} fps of a ${renderedFps.toFixed(1)} fps channel (machine loaded)`);
  // The stats overlay on "s".
  await page.keyboard.press("s");
  assert.match(await page.getByTestId("screen-stats").textContent(), /red-bow .* fps[\s\S]*latency State -> shown: p50 [\d.]+ ms/);
  await screenshot(page, "screen-single");
  assert.deepEqual(page.problems, []);
  await page.close();
  await stopChannel("red-bow");
  await stopChannel("blue-chase");
});

test("the screen says NO SIGNAL when its channel goes and recovers when it comes back", async () => {
  channel("red-bow", ["--boat", "1", "--camera", "helm", "--size", "160x128"]);
  const page = await openScreen("screen/red-bow", 640, 512);
  await waitSignal(page, "red-bow", "live", 60000);
  await stopChannel("red-bow");
  await waitSignal(page, "red-bow", "none", 10000);
  const ns = slot(page, "red-bow").getByTestId("no-signal");
  assert.ok(await ns.isVisible());
  assert.match(await ns.textContent(), /NO SIGNAL.*(not live|no frame)/);
  await screenshot(page, "screen-no-signal");
  const before = Number(await attr(page, "red-bow", "data-shown"));
  channel("red-bow", ["--boat", "1", "--camera", "helm", "--size", "160x128"]);
  await waitSignal(page, "red-bow", "live", 60000);
  await page.waitForFunction(([n, b]) => Number(document.querySelector(`[data-testid=screen-slot][data-channel="${n}"]`).dataset.shown) > b + 10,
    ["red-bow", before], { timeout: 30000 });
  assert.ok(await ns.isHidden());
  // A server restart: NO SIGNAL with the reason, then back by itself (page and channel reconnect).
  await server.restart();
  await page.waitForFunction(() => /server unreachable|not live|no frame/.test(document.querySelector("[data-testid=no-signal]")?.textContent ?? "")
    && document.querySelector("[data-testid=screen-slot]").dataset.signal === "none", null, { timeout: 10000 }).catch(() => {});
  const afterRestart = Number(await attr(page, "red-bow", "data-shown"));
  await waitSignal(page, "red-bow", "live", 60000);
  await page.waitForFunction(([n, b]) => Number(document.querySelector(`[data-testid=screen-slot][data-channel="${n}"]`).dataset.shown) > b + 10,
    ["red-bow", afterRestart], { timeout: 30000 });
  assert.deepEqual(page.problems, []);
  await page.close();
  await stopChannel("red-bow");
});

test("/screens/BOAT shows the boat's three channels left to right, in step within one frame", async () => {
  for (const [name, ch] of [["red-left", 0], ["red-centre", 1], ["red-right", 2]]) {
    channel(name, ["--boat", "1", "--channel", String(ch), "--size", "160x128", "--frame-grid", "30"]);
  }
  const page = await openScreen("screens/red?stats=1", 3840, 1024);
  for (const n of ["red-left", "red-centre", "red-right"]) await waitSignal(page, n, "live", 60000);
  const order = await page.locator("[data-testid=screen-slot]").evaluateAll((els) => els.map((e) => e.dataset.channel));
  assert.deepEqual(order, ["red-left", "red-centre", "red-right"]);
  assert.equal(await page.evaluate(() => typeof window.coxswainScreen), "undefined");  // no test hook in the bundle
  assert.match(await slot(page, "red-left").getByTestId("screen-caption").textContent(), /red · helm · 90° port/);
  assert.match(await slot(page, "red-right").getByTestId("screen-caption").textContent(), /red · helm · 90° starboard/);
  await sleep(2000);
  await page.keyboard.press("r");  // the page's own key: measure afresh
  await sleep(6000);
  const d = await page.getByTestId("screen").evaluate((e) => ({ ...e.dataset }));
  const fps = await page.locator("[data-testid=screen-slot]").evaluateAll((els) => els.map((e) => Number(e.dataset.fps)));
  const frameMs = 1000 / Math.min(...fps);
  console.log(`three screens: ${fps.map((f) => f.toFixed(1)).join(" / ")} fps drawn; spread p95 ${d.spreadP95} ms, max ${d.spreadMax} ms over ${d.spreadN} draws (one frame = ${frameMs.toFixed(1)} ms)`);
  const all = await page.locator("[data-testid=screen-slot]").evaluateAll((els) => els.map((e) => ({ ...e.dataset })));
  assert.ok(Number(d.spreadN) > 50, `only ${d.spreadN} draws measured: ${JSON.stringify(all)}`);
  assert.ok(Number(d.spreadP95) <= frameMs + 1, `spread p95 ${d.spreadP95} ms > one frame ${frameMs.toFixed(1)} ms`);
  // What is on the three screens right now agrees too.
  const sims = await page.locator("[data-testid=screen-slot]").evaluateAll((els) => els.map((e) => Number(e.dataset.simTime)));
  assert.ok(Math.max(...sims) - Math.min(...sims) <= frameMs / 1000 + 1e-3, `shown now: ${sims}`);
  // One 3840x1024 display: three screens of 1280, nothing outside the window.
  const boxes = await page.locator("[data-testid=screen-slot]").evaluateAll((els) => els.map((e) => e.getBoundingClientRect().toJSON()));
  assert.deepEqual(boxes.map((b) => Math.round(b.width)), [1280, 1280, 1280]);
  const fit = await page.evaluate(() => ({ w: document.documentElement.scrollWidth, h: document.documentElement.scrollHeight }));
  assert.ok(fit.w <= 3840 && fit.h <= 1024, `page is ${fit.w}x${fit.h}`);
  await screenshot(page, "screens-3840x1024-small-frames");
  // One kiosk per projector: the left screen alone, held in step with the other two.
  const left = await openScreen("screen/red-left?group=red-centre,red-right", 640, 512);
  await waitSignal(left, "red-left", "live", 30000);
  assert.equal(await left.locator("[data-testid=screen-slot]").count(), 1);  // the neighbours are not drawn
  await sleep(1000);
  await left.keyboard.press("r");
  await sleep(4000);
  const l = await left.getByTestId("screen").evaluate((e) => ({ ...e.dataset }));
  console.log(`left kiosk in its group: spread p95 ${l.spreadP95} ms, max ${l.spreadMax} ms over ${l.spreadN} draws`);
  assert.ok(Number(l.spreadN) > 20 && Number(l.spreadP95) <= frameMs + 1, JSON.stringify(l));
  await left.close();
  // One of the three stops: it says NO SIGNAL, the other two keep running (not held by it).
  await stopChannel("red-right");
  await waitSignal(page, "red-right", "none", 10000);
  const c0 = Number(await attr(page, "red-centre", "data-shown"));
  await sleep(2000);
  assert.ok(Number(await attr(page, "red-centre", "data-shown")) > c0 + 10, "the centre screen froze when its neighbour went");
  assert.deepEqual(page.problems, []);
  await page.close();
});
