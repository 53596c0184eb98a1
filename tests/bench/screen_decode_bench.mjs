// What a channel frame costs the screen page (docs/screens.md "Latency") in
// headless Chromium: a real 1280x1024 JPEG from coxswain-channel (live on a
// real server), decoded and drawn on a canvas by each way a page can:
//   bitmap-blob     createImageBitmap(new Blob([jpeg]))      (what the page does)
//   image-decoder   WebCodecs ImageDecoder on the bytes       (no Blob; secure contexts only)
// each one frame at a time, as the page does. A harness, not a ctest:
//   node tests/bench/screen_decode_bench.mjs [--frames 120] [--size 1280x1024] [--quality 80]
import { spawn } from "node:child_process";
import { existsSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { TestServer, bin, launchBrowser } from "../web/harness.mjs";

const args = process.argv.slice(2);
const arg = (name, def) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? args[i + 1] : def;
};
if (args.includes("--help")) {
  console.log("usage: node tests/bench/screen_decode_bench.mjs [--frames N (120)] [--size WxH (1280x1024)] [--quality Q (80)]");
  process.exit(0);
}
const frames = Number(arg("frames", "120"));
const size = arg("size", "1280x1024");
const quality = arg("quality", "80");
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

const server = await new TestServer("decode-bench", { timeScale: 1 }).start();
const file = join(server.dir, "frame.jpg");
const channel = spawn(join(bin, "client", "coxswain-channel"), [
  "--server", `127.0.0.1:${server.port}`, "--boat", "1", "--channel", "1", "--size", size,
  "--jpeg-quality", quality, "--jpeg", file, "--max-frames", "40"], { stdio: "ignore" });
await new Promise((r) => channel.on("exit", r));
if (!existsSync(file)) throw new Error(`coxswain-channel wrote no frame to ${file}`);
const jpeg = readFileSync(file);
await sleep(200);

const browser = await launchBrowser();
const page = await browser.newPage();
await page.goto(`${server.url}healthz`);  // 127.0.0.1: a secure context, as the tests' pages
const result = await page.evaluate(async ({ bytes, frames }) => {
  const u8 = new Uint8Array(bytes);
  const canvas = document.createElement("canvas");
  document.body.append(canvas);
  const ctx = canvas.getContext("2d", { alpha: false });
  const ways = {
    "bitmap-blob": async () => {
      const b = await createImageBitmap(new Blob([u8], { type: "image/jpeg" }));
      canvas.width = b.width; canvas.height = b.height;
      ctx.drawImage(b, 0, 0);
      b.close();
    },
  };
  if ("ImageDecoder" in window) {
    ways["image-decoder"] = async () => {
      const d = new ImageDecoder({ data: u8, type: "image/jpeg" });
      const { image } = await d.decode();
      canvas.width = image.displayWidth; canvas.height = image.displayHeight;
      ctx.drawImage(image, 0, 0);
      image.close();
      d.close();
    };
  }
  const out = {};
  for (const [name, way] of Object.entries(ways)) {
    for (let i = 0; i < 10; i++) await way();  // warm up
    const ms = [];
    for (let i = 0; i < frames; i++) {
      const t0 = performance.now();
      await way();
      ms.push(performance.now() - t0);
    }
    ms.sort((a, b) => a - b);
    out[name] = { p50: ms[Math.floor(ms.length * 0.5)], p95: ms[Math.floor(ms.length * 0.95)], min: ms[0] };
  }
  return { out, secure: window.isSecureContext, decoder: "ImageDecoder" in window };
}, { bytes: Array.from(jpeg), frames });
await browser.close();
await server.stop();

console.log(`JPEG ${size} at quality ${quality}: ${jpeg.length} bytes; ${frames} frames each, one at a time ` +
            `(secure context ${result.secure}, ImageDecoder ${result.decoder ? "available" : "absent"})`);
for (const [name, r] of Object.entries(result.out)) {
  console.log(`  ${name.padEnd(14)} decode + draw p50 ${r.p50.toFixed(1)} ms, p95 ${r.p95.toFixed(1)} ms, min ${r.min.toFixed(1)} ms`);
}
