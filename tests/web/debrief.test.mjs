// Debrief video in the console: the instructor records an exercise, presses
// "Video…" on the recording, makes the video; the page shows the job's progress,
// then plays the MP4 in a <video> that Chromium decodes (readyState >= 2),
// with the right duration, and a seek lands (the web port answers Range
// requests); the track and telemetry plots and the summary sit beside it.
import assert from "node:assert/strict";
import { after, before, test } from "node:test";
import { TestServer, kToken, launchBrowser, openConsole, screenshot } from "./harness.mjs";

let server;
let browser;

before(async () => {
  server = await new TestServer("debrief", { timeScale: 4 }).start();
  browser = await launchBrowser();
  await server.instructor("wind", "--speed", "6", "--from", "250");
  await server.instructor("record", "start", "--name", "drill");
  await server.afterSim(4);
  await server.instructor("wind", "--speed", "13", "--from", "200");
  await server.afterSim(4);
  await server.instructor("record", "stop");
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

test("the debrief video of a recording plays and seeks in the page, with its plots and summary", async () => {
  const page = await openConsole(browser, server, kToken);
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  const row = page.locator('tr[data-name="drill.coxrec"]');
  await row.waitFor({ timeout: 20000 });
  await row.getByTestId("recording-make-video").click();
  assert.equal(await page.getByTestId("debrief-recording").inputValue(), "drill.coxrec");
  assert.equal(await page.getByTestId("debrief-boat").inputValue(), "red");
  await page.getByTestId("debrief-camera").selectOption("chase");
  const fromS = Number(await page.getByTestId("debrief-from").inputValue());
  const toS = Number(await page.getByTestId("debrief-to").inputValue());
  assert.ok(toS - fromS > 5, `the form holds the recording's range (${fromS}..${toS})`);
  await page.getByTestId("debrief-make").click();
  // The job shows up in the page, then its video replaces the progress.
  await page.getByTestId("debrief-job").first().waitFor({ timeout: 20000 });
  const video = page.getByTestId("debrief-video");
  await video.waitFor({ state: "attached", timeout: 240000 });
  const ready = await page.waitForFunction(() => {
    const v = document.querySelector('[data-testid="debrief-video"]');
    return v && v.readyState >= 2 && Number.isFinite(v.duration) ? { rs: v.readyState, d: v.duration, w: v.videoWidth, h: v.videoHeight } : null;
  }, null, { timeout: 60000 });
  const info = await ready.jsonValue();
  // The range coxswain-debrief used (the form's, clamped to the recording):
  // one frame per 1/30 s of it.
  const used = await page.evaluate(async () => {
    const a = document.querySelector('[data-testid="debrief-file-summary.json"]');
    return (await fetch(a.getAttribute("href"))).json();
  });
  assert.ok(used.from_s >= fromS - 1e-6 && used.to_s <= toS + 1e-6, `range ${used.from_s}..${used.to_s} inside the form's`);
  // (The list's span runs from the first record, an event, to the last; States
  // come 7.5 per sim second here.)
  assert.ok(used.to_s - used.from_s > (toS - fromS) - 0.7, `the whole recording: ${used.from_s}..${used.to_s}`);
  const frames = Math.max(1, Math.round((used.to_s - used.from_s) * 30));
  assert.ok(Math.abs(info.d - frames / 30) < 0.04, `duration ${info.d} s, expected ${frames / 30} s`);
  assert.equal(info.w, 1280);
  assert.equal(info.h, 720);
  // A seek to the middle lands there and the frame is decodable.
  const seek = await page.evaluate(async () => {
    const v = document.querySelector('[data-testid="debrief-video"]');
    const target = v.duration / 2;
    await new Promise((resolve, reject) => {
      v.addEventListener("seeked", resolve, { once: true });
      v.addEventListener("error", () => reject(new Error(v.error?.message ?? "video error")), { once: true });
      v.currentTime = target;
    });
    return { target, at: v.currentTime, rs: v.readyState };
  });
  assert.ok(Math.abs(seek.at - seek.target) < 0.1, `seek to ${seek.target} landed at ${seek.at}`);
  assert.ok(seek.rs >= 2, `readyState ${seek.rs} after the seek`);
  // Plots and summary beside it; the video downloads.
  await page.waitForFunction(() => {
    const img = document.querySelector('[data-testid="debrief-track"]');
    return img && img.complete && img.naturalWidth > 0;
  }, null, { timeout: 20000 });
  await page.getByTestId("debrief-summary").locator("table").waitFor({ timeout: 20000 });
  const summary = await page.getByTestId("debrief-summary").textContent();
  assert.match(summary, /Max speed/);
  assert.match(summary, /wind .*13 kn by /);
  const href = await page.getByTestId("debrief-file-video.mp4").getAttribute("href");
  assert.match(href, /^debrief\/drill-red-chase-\d+\/video\.mp4$/);
  await page.getByTestId("debrief-viewer").scrollIntoViewIfNeeded();
  await screenshot(page, "console-debrief");
  assert.deepEqual(page.problems, []);
  await page.close();
});
