// The instructor console in a real browser against the real server: log in
// with the token, see every boat on the map, change the wind in the page and
// read it back with the instructor CLI (and see the boats drift), get the
// server's reason for a refused value, and ride out a server restart.
import assert from "node:assert/strict";
import { after, before, test } from "node:test";
import { TestServer, assertBoatDrawnAt, boatIn, drawnSimTime, kToken, launchBrowser, mapView, openConsole, pauseAndDraw,
         pixelsNear, screenshot, waitDrawn } from "./harness.mjs";

let server;
let browser;
let page;

before(async () => {
  server = await new TestServer("console").start();
  browser = await launchBrowser();
  page = await openConsole(browser, server, kToken);
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

test("the instructor is logged in and the map shows every boat, the ferry and the buoys", async () => {
  assert.match(await page.getByTestId("role").textContent(), /instructor ines/);
  await page.locator(".map-label.boat", { hasText: "red" }).waitFor({ timeout: 20000 });
  const map = await page.getByTestId("map").boundingBox();
  for (const name of ["red", "blue"]) {
    const label = page.locator(".map-label.boat", { hasText: name });
    await label.waitFor();
    const x = Number(await label.getAttribute("data-x"));
    const y = Number(await label.getAttribute("data-y"));
    assert.ok(x > 0 && x < map.width && y > 0 && y < map.height, `${name} at (${x}, ${y}) is outside the map ${map.width}x${map.height}`);
  }
  await page.locator(".map-label.traffic", { hasText: "ferry" }).waitFor();
  // The corridor's 40 buoys arrived (they come once a second, not in every
  // State): the map's bar says so and the map has drawn them.
  await page.locator(".map-info", { hasText: "40 buoys" }).waitFor({ timeout: 10000 });
  // Hold the world still, then check the server's boats and buoys are drawn
  // where the map's geometry (its centre and scale) puts them.
  const st = await pauseAndDraw(server, page);
  const course = st.course ?? (await server.until((x) => !!x.course, "a State with the course")).course;
  assert.equal(course.buoys.length, 40);
  const view = await mapView(page);
  assert.equal(view.buoys, 40);
  for (const name of ["red", "blue"]) {
    const { sx, sy } = await assertBoatDrawnAt(page, st, name);
    // A map mirrored in y (or x) would draw it elsewhere: the point is well
    // off the centre lines (red at x 0 and blue at x 25 swap places in x).
    assert.ok(Math.abs(sy - view.box.height / 2) > 20, `${name} at ${sy} px is too near the map's middle row to tell a mirror`);
    assert.ok(Math.abs(sx - view.box.width / 2) > 5, `${name} at ${sx} px is on the map's middle column`);
  }
  // A port buoy is drawn red and a starboard one green where the map puts them
  // (their floating position in the State, by course index, else the chart).
  const at = (i) => {
    const p = (st.buoys ?? []).find((x) => (x.index ?? 0) === i)?.position_m;
    return view.toCanvas(p ? p.x ?? 0 : course.buoys[i].x_m ?? 0, p ? p.y ?? 0 : course.buoys[i].y_m ?? 0);
  };
  const port = await pixelsNear(page, ...at(12), 2, [229, 56, 59]);  // #e5383b
  const starboard = await pixelsNear(page, ...at(32), 2, [43, 182, 115]);  // #2bb673
  assert.ok(port >= 3, `port buoy P (index 12) at ${at(12)}: ${port} red pixels`);
  assert.ok(starboard >= 3, `starboard buoy (index 32) at ${at(32)}: ${starboard} green pixels`);
  await server.instructor("resume");
  assert.equal(await page.locator(".map-label.boat").count(), 2);
  // Boats table lists both with telemetry.
  const rows = await page.getByTestId("boats-table").locator("tbody tr").allTextContents();
  assert.equal(rows.length, 2);
  assert.ok(rows.some((r) => r.includes("red")) && rows.some((r) => r.includes("blue")), rows.join(" | "));
  await screenshot(page, "console-instructor");
});

test("changing the wind in the page reaches the server and makes the boats drift", async () => {
  // Calm air: the idle boats (forward gear, idle: they creep ahead, north) do not
  // move east or west.
  const s0 = await server.state();
  const s1 = await server.afterSim(12);
  const calmDx = boatIn(s1, "red").position_m.x - boatIn(s0, "red").position_m.x;

  await page.getByTestId("wind-speed").fill("30");
  await page.getByTestId("wind-from").fill("90");
  await page.getByTestId("wind-gust").fill("0");
  await page.getByTestId("wind-apply").click();
  await page.getByTestId("wind-status").filter({ hasText: "applied" }).waitFor({ timeout: 10000 });

  const s2 = await server.fresh();
  const wind = s2.environment.wind;
  assert.ok(Math.abs(wind.speed_mps - 30 * 1852 / 3600) < 0.01, `server wind ${wind.speed_mps} m/s`);
  assert.ok(Math.abs(wind.from_deg - 90) < 1e-6, `server wind from ${wind.from_deg}`);
  const s3 = await server.afterSim(12);
  const dx = boatIn(s3, "red").position_m.x - boatIn(s2, "red").position_m.x;
  const dy = boatIn(s3, "red").position_m.y - boatIn(s2, "red").position_m.y;
  // A 30 kn easterly pushes the boat west.
  assert.ok(Math.abs(calmDx) < 1.0, `calm air: drift east ${calmDx.toFixed(2)} m in 12 s`);
  assert.ok(dx < calmDx - 2.0, `30 kn easterly: drift east ${dx.toFixed(2)} m in 12 s (calm ${calmDx.toFixed(2)} m)`);
  // The page shows the new wind and the event.
  await page.getByTestId("events-list").filter({ hasText: "wind" }).waitFor();
  await screenshot(page, "console-after-wind");
  console.log(`westward drift in 12 s of sim time: calm ${(-calmDx).toFixed(2)} m, 30 kn easterly ${(-dx).toFixed(2)} m (north ${dy.toFixed(2)} m)`);
});

test("a value out of range is refused with the server's reason and nothing changes", async () => {
  const before = (await server.state()).environment.time_scale;
  await page.getByTestId("time-scale").fill("1000");
  await page.getByTestId("time-apply").click();
  const status = page.getByTestId("time-status");
  await status.filter({ hasText: "out of range" }).waitFor({ timeout: 10000 });
  assert.match(await status.textContent(), /100/);  // the allowed range is named
  await page.getByTestId("toast-refused").first().waitFor();
  assert.equal((await server.fresh()).environment.time_scale, before);
  await screenshot(page, "console-refused");
});

test("the shadowing, current and waves controls apply live", async () => {
  await page.getByTestId("shadow-enabled").check();
  await page.getByTestId("shadow-reach").fill("220");
  await page.getByTestId("shadow-apply").click();
  await page.getByTestId("shadow-status").filter({ hasText: "applied" }).waitFor({ timeout: 10000 });
  await page.getByTestId("current-speed").fill("1.5");
  await page.getByTestId("current-toward").fill("180");
  await page.getByTestId("current-apply").click();
  await page.getByTestId("current-status").filter({ hasText: "applied" }).waitFor({ timeout: 10000 });
  await page.getByTestId("sea-spectral").check();
  await page.getByTestId("sea-wmo").selectOption("3");
  await page.getByTestId("sea-apply").click();
  await page.getByTestId("sea-status").filter({ hasText: "applied" }).waitFor({ timeout: 10000 });
  const env = (await server.fresh()).environment;
  assert.equal(env.shadow.enabled, true);
  assert.equal(env.shadow.reach_m, 220);
  assert.ok(Math.abs(env.sea.current_north_mps + 1.5 * 1852 / 3600) < 1e-6, JSON.stringify(env.sea));
  assert.equal(env.sea.sea_state?.wmo_code, 3, `server sea ${JSON.stringify(env.sea)}`);
});

test("session controls: pause and resume, spawn and remove a boat, add and remove a vessel", async () => {
  await page.getByTestId("session-pause").click();
  await page.getByTestId("session-clock").filter({ hasText: "paused" }).waitFor({ timeout: 10000 });
  await server.until((st) => st.environment.paused === true, "paused");
  await page.getByTestId("session-pause").click();  // now "Resume"
  await page.getByTestId("session-clock").filter({ hasText: "running" }).waitFor({ timeout: 10000 });
  await server.until((st) => st.environment.paused === false, "running");

  await page.getByTestId("spawn-name").fill("green");
  await page.getByTestId("spawn-x").fill("-40");
  await page.getByTestId("spawn-y").fill("10");
  await page.getByTestId("spawn-heading").fill("90");
  await page.getByTestId("spawn-apply").click();
  await page.getByTestId("spawn-status").filter({ hasText: "applied" }).waitFor({ timeout: 10000 });
  await page.locator(".map-label.boat", { hasText: "green" }).waitFor({ timeout: 10000 });
  const green = boatIn(await server.fresh(), "green");
  // Put exactly where the form said (its reset pose), and still near it: the
  // 30 kn easterly of the earlier test pushes it while a loaded machine answers.
  assert.deepEqual([green.reset_pose?.x_m, green.reset_pose?.y_m, green.reset_pose?.heading_deg], [-40, 10, 90]);
  assert.ok(Math.abs(green.position_m.x + 40) < 10 && Math.abs(green.position_m.y - 10) < 8 &&
            Math.abs(green.heading_deg - 90) < 25, `green at ${JSON.stringify(green.position_m)} heading ${green.heading_deg}`);

  await page.getByTestId("traffic-name").fill("tanker");
  await page.getByTestId("traffic-waypoints").fill("-200,-100; 200,-100");
  await page.getByTestId("traffic-apply").click();
  await page.getByTestId("traffic-status").filter({ hasText: "applied" }).waitFor({ timeout: 10000 });
  await page.getByTestId("traffic-list").filter({ hasText: "tanker" }).waitFor({ timeout: 10000 });
  await page.locator(".map-label.traffic", { hasText: "tanker" }).waitFor({ timeout: 10000 });
  const tanker = (await server.fresh()).traffic.find((t) => t.name === "tanker");
  assert.ok(tanker, "the server has the tanker");
  // A waypoint list that does not parse never leaves the page.
  await page.getByTestId("traffic-waypoints").fill("nowhere");
  await page.getByTestId("traffic-apply").click();
  await page.getByTestId("traffic-status").filter({ hasText: "waypoints" }).waitFor();
  await page.getByTestId(`traffic-remove-${tanker.id}`).click();
  await page.locator(".map-label.traffic", { hasText: "tanker" }).waitFor({ state: "detached", timeout: 10000 });
  assert.equal((await server.fresh()).traffic.some((t) => t.name === "tanker"), false);

  // Remove green: select it, confirm the dialog.
  page.once("dialog", (d) => d.accept());
  await page.locator(".map-label.boat", { hasText: "green" }).click();
  await page.getByTestId("boat-detail-title").filter({ hasText: "green" }).waitFor();
  await page.getByTestId("boat-remove").click();
  await page.locator(".map-label.boat", { hasText: "green" }).waitFor({ state: "detached", timeout: 10000 });
  assert.equal((await server.fresh()).boats.some((b) => b.name === "green"), false);
});

test("the production bundle has no global handle to the live connection", async () => {
  // Logged in and live: the page the server serves exposes nothing on window
  // (the store, the instructor connection and the map exist only in a Vite dev build).
  await page.getByTestId("link-status").filter({ hasText: "live" }).waitFor({ timeout: 20000 });
  assert.equal(await page.evaluate(() => typeof window.coxswain), "undefined");
  assert.deepEqual(await page.evaluate(() => Object.keys(window).filter((k) => /coxswain/i.test(k))), []);
});

test("the map follows a boat, and zooms with the wheel", async () => {
  await page.getByTestId("map-follow").selectOption({ label: "red" });
  await page.waitForTimeout(500);
  const map = await page.getByTestId("map").boundingBox();
  const red = page.locator(".map-label.boat", { hasText: "red" });
  const x = Number(await red.getAttribute("data-x"));
  const y = Number(await red.getAttribute("data-y"));
  assert.ok(Math.abs(x - map.width / 2) < 3 && Math.abs(y - map.height / 2) < 3, `red at (${x}, ${y}) of ${map.width}x${map.height}`);
  // The scale the map draws at (its canvas's data-scale; the bar shows it rounded).
  const drawnScale = () => page.locator(".map-canvas").evaluate((c) => Number(c.dataset.scale));
  const scale0 = await drawnScale();
  await page.mouse.move(map.x + map.width / 2, map.y + map.height / 2);
  await page.mouse.wheel(0, -400);
  await page.waitForFunction((s0) => Number(document.querySelector(".map-canvas").dataset.scale) > s0 * 1.5, scale0, { timeout: 5000 });
  // The + button zooms in by 1.5 (as drawn on the next frame).
  const scale1 = await drawnScale();
  await page.getByTitle("Zoom in").click();
  await page.waitForFunction((s1) => Number(document.querySelector(".map-canvas").dataset.scale) !== s1, scale1, { timeout: 5000 });
  const scale2 = await drawnScale();
  assert.ok(Math.abs(scale2 / scale1 - 1.5) < 1e-6, `zoom in ${scale1} -> ${scale2} px/m`);
  await page.getByTestId("map-follow").selectOption("0");
});

test("recording starts and stops from the page and the recording is listed", async () => {
  await page.getByTestId("record-name").fill("web-drill");
  await page.getByTestId("record-start").click();
  await page.getByTestId("record-status").filter({ hasText: "applied" }).waitFor({ timeout: 10000 });
  await page.getByTestId("rec-indicator").filter({ hasText: "web-drill.coxrec" }).waitFor({ timeout: 10000 });
  let list = JSON.parse(await server.instructor("recordings", "--json"));
  let rec = (list.recordings ?? []).find((r) => r.name === "web-drill.coxrec");
  assert.ok(rec && rec.active, `server lists ${JSON.stringify(list)}`);
  await server.afterSim(4);
  await page.getByTestId("record-stop").click();
  await page.getByTestId("record-status").filter({ hasText: "stop recording applied" }).waitFor({ timeout: 10000 });
  await page.getByTestId("rec-indicator").waitFor({ state: "hidden", timeout: 10000 });
  // The page's list shows it complete, as does the server.
  await page.getByTestId("recordings-table").locator("tr[data-name='web-drill.coxrec']", { hasText: "complete" })
    .waitFor({ timeout: 15000 });
  list = JSON.parse(await server.instructor("recordings", "--json"));
  rec = list.recordings.find((r) => r.name === "web-drill.coxrec");
  assert.equal(rec.complete, true);
  assert.ok(rec.duration_s >= 4, `recorded ${rec.duration_s} s of sim time`);
  assert.deepEqual([...rec.boats].sort(), ["blue", "red"]);
  // Its name in the list downloads the file from the server.
  const link = page.getByTestId("recordings-table").locator("tr[data-name='web-drill.coxrec'] a");
  const res = await page.request.get(new URL(await link.getAttribute("href"), server.url).href);
  assert.equal(res.status(), 200);
  const body = await res.body();
  assert.equal(body.subarray(0, 6).toString(), "COXREC");
  assert.equal(body.length, Number(rec.size_bytes));
  await screenshot(page, "console-recordings");
});

test("the page reconnects by itself when the server restarts", async () => {
  await server.restart();
  await page.getByTestId("link-status").filter({ hasText: "live" }).waitFor({ timeout: 30000 });
  // States flow again: the boats are back on the map from the restarted server.
  await page.locator(".map-label.boat", { hasText: "blue" }).waitFor({ timeout: 20000 });
  // The map draws the restarted server's States as they come.
  await waitDrawn(page, (await drawnSimTime(page)) + 1);
  await screenshot(page, "console-reconnected");
  assert.deepEqual(page.problems.filter((p) => !p.includes("WebSocket")), []);
});
