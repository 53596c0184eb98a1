// What the web console costs the browser, measured in headless Chromium
// against the real server (a harness, not a ctest; docs/console.md keeps
// the latest figures):
//   node tests/bench/console_bench.mjs [--seconds 20] [--boats 2,16]
// For each boat count: the State's size and its protobuf decode timed over
// 2,000 decodes (Chromium's clock is coarse), States received per second
// (the server sends 60), and per State the decode and the store update; per animation
// frame the map draw; per 10 Hz UI tick the panels and plots. 2 boats is the
// baseline of the same run.
import { boatIn, kToken, launchBrowser, openConsole, TestServer, testScenario } from "../web/harness.mjs";

const args = process.argv.slice(2);
const arg = (name, def) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? args[i + 1] : def;
};
if (args.includes("--help")) {
  console.log("usage: node tests/bench/console_bench.mjs [--seconds S (20)] [--boats N,N,... (2,16)]");
  process.exit(0);
}
const seconds = Number(arg("seconds", "20"));
const counts = arg("boats", "2,16").split(",").map(Number);

const fmt = (x) => x.toFixed(3);
const rows = [];
for (const n of counts) {
  const boats = Array.from({ length: n }, (_, i) => ({
    name: `boat${i + 1}`, spawn: { x_m: (i % 8) * 25, y_m: Math.floor(i / 8) * 40, heading_deg: 0 } }));
  const server = await new TestServer(`bench-${n}`, {
    scenario: testScenario({ boats }), timeScale: 1,
    config: { physics_rate_hz: 240, state_rate_hz: 60, log_level: "warn" },
  }).start();
  const browser = await launchBrowser();
  const page = await openConsole(browser, server, kToken, "bench");
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 30000 });
  await page.waitForTimeout(5000);  // warm up (JIT, plots built)
  const before = await page.evaluate(() => ({ n: window.coxswain.store.statesReceived, t: performance.now() }));
  process.stdout.write(`${n} boats: measuring ${seconds} s `);
  for (let i = 0; i < seconds; i++) {
    await page.waitForTimeout(1000);
    process.stdout.write(".");
  }
  process.stdout.write("\n");
  const r = await page.evaluate((b) => {
    const s = window.coxswain.stats;
    const now = performance.now();
    return {
      statesPerS: (window.coxswain.store.statesReceived - b.n) / ((now - b.t) / 1000),
      decode: s.decode.summary(), store: s.store.summary(), map: s.map.summary(), panels: s.panels.summary(),
      stateBytes: s.lastStateBytes ? s.lastStateBytes.length : 0,
      decodeLoopMs: s.decodeLoop(2000),
      heapMiB: performance.memory ? performance.memory.usedJSHeapSize / 1048576 : -1,
    };
  }, before);
  const state = await server.state();
  boatIn(state, "boat1");
  rows.push({ n, ...r });
  await browser.close();
  await server.stop();
}

console.log("\nboats | State bytes | decode (2,000 in a loop) [ms] | States/s | decode mean / p99 [ms] | store mean / p99 [ms] | map draw mean / p99 [ms] | panels mean / p99 [ms] | JS heap [MiB]");
console.log("---|---|---|---|---|---|---|---|---");
for (const r of rows) {
  console.log(`${r.n} | ${r.stateBytes} | ${fmt(r.decodeLoopMs)} | ${r.statesPerS.toFixed(1)} | ${fmt(r.decode.mean)} / ${fmt(r.decode.p99)} | ${fmt(r.store.mean)} / ${fmt(r.store.p99)} | ` +
              `${fmt(r.map.mean)} / ${fmt(r.map.p99)} | ${fmt(r.panels.mean)} / ${fmt(r.panels.p99)} | ${r.heapMiB.toFixed(1)}`);
}
