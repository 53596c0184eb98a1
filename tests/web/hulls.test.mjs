// Boat types on the console map: the server sends each type's hull in the
// stream (State.hulls), and the map draws each boat with its own type's
// outline to scale — the 8.7 m patrol RIB (deploy/boats/patrol870.json, a
// mesh) 1.4 times as long as the 6.2 m Brio 620 beside it.
import assert from "node:assert/strict";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { TestServer, launchBrowser, openConsole, screenshot, source, testScenario } from "./harness.mjs";

const scenario = testScenario({
  name: "two types",
  boats: [
    { name: "red", spawn: { x_m: 0.0, y_m: 0.0, heading_deg: 0.0 } },
    { name: "patrol", boat_file: join(source, "deploy", "boats", "patrol870.json"),
      spawn: { x_m: 25.0, y_m: 0.0, heading_deg: 0.0 } },
  ],
  traffic: [],
});
let server;
let browser;

before(async () => {
  server = await new TestServer("hulls", { scenario }).start();
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

test("the map draws each boat with its own type's hull, to scale", async () => {
  const page = await openConsole(browser, server, "web-test-token");
  await page.locator(".map-label.boat", { hasText: "patrol" }).waitFor({ timeout: 20000 });
  await page.waitForFunction(() => window.coxswain.store.hulls.size === 2, null, { timeout: 10000 });
  const types = await page.evaluate(() => [...window.coxswain.store.hulls.keys()].sort());
  assert.deepEqual(types, ["Duarry Brio 620 + Suzuki DF140", "Patrol RIB 870 + Mercury Verado 350"]);
  // 10 px per metre over both boats (idling ahead in gear), drawn now; then
  // measure each hull's drawn length in the same frame.
  const drawn = await page.evaluate(() => {
    const { store, map } = window.coxswain;
    const boats = store.state.boats;
    map.setFollow(0);
    map.touched = true;
    map.scale = 10;
    map.cx = boats.reduce((a, b) => a + b.positionM.x, 0) / boats.length;
    map.cy = boats.reduce((a, b) => a + b.positionM.y, 0) / boats.length + 4;
    map.draw();
    const canvas = document.querySelector(".map-canvas");
    const g = canvas.getContext("2d");
    const dpr = window.devicePixelRatio || 1;
    const img = g.getImageData(0, 0, canvas.width, canvas.height);
    const px = (x, y) => { const i = (y * canvas.width + x) * 4; return img.data.slice(i, i + 3).join(","); };
    const out = {};
    for (const b of store.state.boats) {
      // The fill colour 3 m forward of the transom, then every pixel of it within 12 m.
      const [sx, sy] = map.toScreen(b.positionM.x, b.positionM.y + 3);
      const fill = px(Math.round(sx * dpr), Math.round(sy * dpr));
      let top = Infinity, bottom = -Infinity;
      const r = Math.round(12 * 10 * dpr);
      for (let y = Math.max(0, Math.round(sy * dpr) - r); y < Math.min(canvas.height, Math.round(sy * dpr) + r); y++) {
        for (let x = Math.max(0, Math.round(sx * dpr) - r / 3); x < Math.min(canvas.width, Math.round(sx * dpr) + r / 3); x++) {
          if (px(x, y) === fill) { top = Math.min(top, y); bottom = Math.max(bottom, y); }
        }
      }
      out[b.name] = { lengthPx: (bottom - top + 1) / dpr, fill, type: b.boatType };
    }
    return out;
  });
  await screenshot(page, "hulls-map");
  assert.equal(drawn.patrol.type, "Patrol RIB 870 + Mercury Verado 350");
  assert.notEqual(drawn.red.fill, drawn.patrol.fill);
  // 8.7 m and 6.2 m at 10 px/m, give or take the outline's stroke and a cube.
  assert.ok(Math.abs(drawn.patrol.lengthPx - 87) <= 4, `patrol drawn ${drawn.patrol.lengthPx} px long`);
  assert.ok(Math.abs(drawn.red.lengthPx - 62) <= 4, `red drawn ${drawn.red.lengthPx} px long`);
  const ratio = drawn.patrol.lengthPx / drawn.red.lengthPx;
  assert.ok(Math.abs(ratio - 8.7 / 6.2) < 0.08, `length ratio ${ratio}`);
});
