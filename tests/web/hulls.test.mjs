// Boat types on the console map: the server sends each type's hull in the
// stream (State.hulls), and the map draws each boat with its own type's
// outline to scale — the 8.7 m patrol RIB (deploy/boats/patrol870.json, a
// mesh) 1.4 times as long as the 6.2 m Brio 620 beside it.
import assert from "node:assert/strict";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { TestServer, launchBrowser, mapView, openConsole, pauseAndDraw, screenshot, source, testScenario } from "./harness.mjs";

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
  // The server gives each boat its type (the page draws the type's hull).
  const st = await pauseAndDraw(server, page);
  assert.deepEqual(st.boats.map((b) => b.boat_type).sort(), ["Duarry Brio 620 + Suzuki DF140", "Patrol RIB 870 + Mercury Verado 350"]);
  // Zoom in as a user would (follow red, press + until about 10 px per metre),
  // then measure each hull's drawn length around where the server has it.
  await page.getByTestId("map-follow").selectOption({ label: "red" });
  const scale = () => page.locator(".map-canvas").evaluate((c) => Number(c.dataset.scale));
  for (let i = 0; i < 20 && (await scale()) < 8; i++) {
    const s0 = await scale();
    await page.getByTitle("Zoom in").click();
    await page.waitForFunction((x) => Number(document.querySelector(".map-canvas").dataset.scale) !== x, s0, { timeout: 5000 });
  }
  // Each boat measured with the map following it (the world is paused, so
  // where the server has it is where it is drawn; the two may lie further
  // apart than one zoomed-in view).
  const drawn = {};
  for (const b of st.boats) {
    const cx0 = Number(await page.locator(".map-canvas").getAttribute("data-cx"));
    await page.getByTestId("map-follow").selectOption({ label: b.name });
    if (Math.abs(cx0 - b.position_m.x) > 0.05) {
      await page.waitForFunction((x) => Math.abs(Number(document.querySelector(".map-canvas").dataset.cx) - x) < 0.05,
                                 b.position_m.x, { timeout: 5000 });
    }
    const view = await mapView(page);
    assert.ok(view.scale >= 8 && view.scale < 13, `zoomed to ${view.scale} px/m`);
    const at = view.toCanvas(b.position_m.x, b.position_m.y + 3);
    drawn[b.name] = await page.locator(".map-canvas").evaluate((canvas, [[sx, sy], scale, type]) => {
      const g = canvas.getContext("2d");
      const dpr = window.devicePixelRatio || 1;
      const img = g.getImageData(0, 0, canvas.width, canvas.height);
      const px = (x, y) => { const i = (y * canvas.width + x) * 4; return img.data.slice(i, i + 3).join(","); };
      // The fill colour 3 m forward of the server's position, then every pixel of it within 12 m.
      const fill = px(Math.round(sx * dpr), Math.round(sy * dpr));
      // The hull's fill is shaded (the bow lighter than the body): a pixel of
      // the hull is one within 60 levels of the sampled fill in each channel.
      const f = fill.split(",").map(Number);
      const near = (x, y) => {
        const i = (y * canvas.width + x) * 4;
        return Math.abs(img.data[i] - f[0]) <= 60 && Math.abs(img.data[i + 1] - f[1]) <= 60 && Math.abs(img.data[i + 2] - f[2]) <= 60;
      };
      let top = Infinity, bottom = -Infinity;
      const r = Math.round(12 * scale * dpr);
      for (let y = Math.max(0, Math.round(sy * dpr) - r); y < Math.min(canvas.height, Math.round(sy * dpr) + r); y++) {
        for (let x = Math.max(0, Math.round(sx * dpr) - Math.round(r / 3)); x < Math.min(canvas.width, Math.round(sx * dpr) + Math.round(r / 3)); x++) {
          if (near(x, y)) { top = Math.min(top, y); bottom = Math.max(bottom, y); }
        }
      }
      return { lengthM: (bottom - top + 1) / dpr / scale, fill, type };
    }, [at, view.scale, b.boat_type]);
  }
  await screenshot(page, "hulls-map");
  assert.equal(drawn.patrol.type, "Patrol RIB 870 + Mercury Verado 350");
  assert.notEqual(drawn.red.fill, drawn.patrol.fill);
  // 8.7 m and 6.2 m at the drawn scale, give or take the outline's stroke and a cube.
  assert.ok(Math.abs(drawn.patrol.lengthM - 8.7) <= 0.45, `patrol drawn ${drawn.patrol.lengthM} m long`);
  assert.ok(Math.abs(drawn.red.lengthM - 6.2) <= 0.45, `red drawn ${drawn.red.lengthM} m long`);
  const ratio = drawn.patrol.lengthM / drawn.red.lengthM;
  assert.ok(Math.abs(ratio - 8.7 / 6.2) < 0.08, `length ratio ${ratio}`);
  await server.instructor("resume");
});
