// Latency of the trainee's screens at full size (docs/screens.md "Latency"):
// from a State arriving in the page (the page follows the State stream as an
// observer and notes when each sim time arrived) to the frame of that sim
// time DRAWN on the page, with real coxswain-channel processes rendering
// 1280x1024 — one channel, then the three of the 270-degree view on one
// 3840x1024 page. The figures go to test-output/web/screens-latency.json and
// the log; they are measured, not asserted (the machine is shared), except
// that there are enough of them (the in-step bound is asserted in
// screens.test.mjs, where llvmpipe keeps up with the frame grid).
import assert from "node:assert/strict";
import { spawn } from "node:child_process";
import { openSync, readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { TestServer, bin, launchBrowser, output, screenshot } from "./harness.mjs";

let server;
let browser;
const children = [];
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const results = {};

function channel(name, ch, extra = []) {
  const log = openSync(join(output, `screens-latency-${name}.log`), "w");
  children.push(spawn(join(bin, "client", "coxswain-channel"), [
    "--server", `127.0.0.1:${server.port}`, "--name", name, "--boat", "1", "--channel", String(ch),
    "--size", "1280x1024", "--stats", join(server.dir, `${name}.json`), ...extra], { stdio: ["ignore", log, log] }));
}

const channelStats = (name) => JSON.parse(readFileSync(join(server.dir, `${name}.json`), "utf8"));

async function measure(page, names, seconds) {
  for (const n of names) {
    await page.waitForFunction((c) => document.querySelector(`[data-testid=screen-slot][data-channel="${c}"]`)?.dataset.signal === "live",
      n, { timeout: 90000 });
  }
  await sleep(4000);  // warm up: the channels' first frames, the page's decoders
  await page.keyboard.press("r");  // the page's own key: measure afresh
  const shown0 = await page.locator("[data-testid=screen-slot]").evaluateAll((els) => els.map((e) => Number(e.dataset.shown)));
  const t0 = Date.now();
  await sleep(seconds * 1000);
  await page.waitForTimeout(300);  // the page refreshes its figures 4 times a second
  const d = await page.getByTestId("screen").evaluate((e) => ({ ...e.dataset }));
  const shown1 = await page.locator("[data-testid=screen-slot]").evaluateAll((els) => els.map((e) => Number(e.dataset.shown)));
  const dt = (Date.now() - t0) / 1000;
  return {
    latency_p50_ms: Number(d.latencyP50), latency_p95_ms: Number(d.latencyP95), samples: Number(d.latencyN),
    received_to_shown_p50_ms: Number(d.inPageP50), received_to_shown_p95_ms: Number(d.inPageP95),
    // by the server's stamps: State built -> its frame at the server, and server -> page
    channel_leg_p50_ms: Number(d.channelLegP50), channel_leg_p95_ms: Number(d.channelLegP95),
    relay_leg_p50_ms: Number(d.relayLegP50), relay_leg_p95_ms: Number(d.relayLegP95),
    received_to_decoded_p50_ms: Number(d.decodeP50),
    decoded_to_shown_p50_ms: Number(d.holdP50),
    spread_p95_ms: Number(d.spreadP95), spread_max_ms: Number(d.spreadMax),
    fps_drawn: shown1.map((s, i) => Number(((s - shown0[i]) / dt).toFixed(1))),
    channel_state_to_jpeg_ms: names.map((n) => Number(channelStats(n).latency_ms_mean.toFixed(1))),
    channel_draw_ms: names.map((n) => Number(channelStats(n).draw_ms.toFixed(1))),
  };
}

before(async () => {
  server = await new TestServer("screens-latency", { timeScale: 1, config: { state_rate_hz: 60 } }).start();
  browser = await launchBrowser();
});

after(async () => {
  for (const c of children) c.kill("SIGTERM");
  await browser?.close();
  await server?.stop();
  writeFileSync(join(output, "screens-latency.json"), JSON.stringify(results, null, 2));
});

test("one channel at 1280x1024: State -> frame shown", async () => {
  channel("red-centre", 1);
  const page = await browser.newPage({ viewport: { width: 1280, height: 1024 } });
  await page.goto(`${server.url}screen/red-centre`);
  const r = await measure(page, ["red-centre"], 12);
  results.one_channel = r;
  console.log(`one channel 1280x1024: latency p50 ${r.latency_p50_ms} ms, p95 ${r.latency_p95_ms} ms (${r.samples} frames), ` +
              `${r.fps_drawn} fps drawn; legs p50: channel ${r.channel_leg_p50_ms} ms, relay ${r.relay_leg_p50_ms} ms, in the page (received -> shown) ${r.received_to_shown_p50_ms} ms; channel State->JPEG ${r.channel_state_to_jpeg_ms} ms, draw ${r.channel_draw_ms} ms`);
  assert.ok(r.samples >= 24, `only ${r.samples} frames measured`);
  assert.ok(r.latency_p50_ms > 0 && r.latency_p95_ms < 5000);
  // The legs, by the server's stamps, are measured and add up to about the whole.
  assert.ok(r.channel_leg_p50_ms > 0 && r.relay_leg_p50_ms >= 0, JSON.stringify(r));
  const legs = r.channel_leg_p50_ms + r.relay_leg_p50_ms + r.received_to_shown_p50_ms;
  assert.ok(Math.abs(legs - r.latency_p50_ms) < 0.5 * r.latency_p50_ms, `legs ${legs} ms against ${r.latency_p50_ms} ms`);
  await page.close();
});

test("three channels at 1280x1024 on one 3840x1024 page: latency and spread", async () => {
  // The three on a 10 Hz frame grid (they share this machine's two cores with
  // the server and the browser); the centre one restarts on it too.
  for (const c of children.splice(0)) c.kill("SIGTERM");
  await sleep(500);
  channel("red-left", 0, ["--frame-grid", "10"]);
  channel("red-centre", 1, ["--frame-grid", "10"]);
  channel("red-right", 2, ["--frame-grid", "10"]);
  const page = await browser.newPage({ viewport: { width: 3840, height: 1024 } });
  await page.goto(`${server.url}screens/red`);
  const names = ["red-left", "red-centre", "red-right"];
  const r = await measure(page, names, 12);
  results.three_channels = r;
  console.log(`three channels 1280x1024: latency p50 ${r.latency_p50_ms} ms, p95 ${r.latency_p95_ms} ms (${r.samples} frames), ` +
              `${r.fps_drawn.join(" / ")} fps drawn, in the page ${r.received_to_shown_p50_ms} ms, spread p95 ${r.spread_p95_ms} ms, max ${r.spread_max_ms} ms; ` +
              `channels State->JPEG ${r.channel_state_to_jpeg_ms.join(" / ")} ms, draw ${r.channel_draw_ms.join(" / ")} ms`);
  assert.ok(r.samples >= 12, `only ${r.samples} frames measured`);
  const order = await page.locator("[data-testid=screen-slot]").evaluateAll((els) => els.map((e) => e.dataset.channel));
  assert.deepEqual(order, names);
  await screenshot(page, "screens-3840x1024");
  await page.close();
});
