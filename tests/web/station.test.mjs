// The instructor's station (issue 13) in a real browser against the real
// server: what a first-time instructor found broken, each checked on screen.
// Sea-state fields show what the WMO code means; applying a form sends back
// the exact value of every untouched field; the plots' legends show values;
// boats keep their colour and row across a scenario load; a trainee who
// leaves is shown as gone; joins and leaves are events, and a console that
// comes late sees the events before it; labels never cover vessels; the
// layout holds at 1024x768, 1600x1000, 1920x1080 and 2560x1440.
import assert from "node:assert/strict";
import { spawn } from "node:child_process";
import { writeFileSync } from "node:fs";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { TestServer, bin, boatIn, kToken, launchBrowser, openConsole, screenshot, testScenario } from "./harness.mjs";

let server;
let browser;

const scenario = testScenario({
  environment: {
    // 1.0 m/s gusts: 1.94 kn on screen, which must not come back as 0.977 m/s.
    wind: { speed_mps: 4.0, from_deg: 250.0, gust_mps: 1.0, gust_period_s: 10.0 },
    sea: { swell: [] },
    shadow: { enabled: false, reach_m: 150.0 },
  },
});

before(async () => {
  server = await new TestServer("station", { scenario, timeScale: 2 }).start();
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

test("range and bearing, right-click actions, keyboard shortcuts and the zoom range on the map", async () => {
  const page = await openConsole(browser, server, kToken);
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  const label = (name) => page.locator(".map-label.boat", { hasText: name });
  await label("blue").waitFor({ timeout: 20000 });
  await sleep(500);
  const map = await page.getByTestId("map").boundingBox();
  const at = async (name) => {
    const l = label(name);
    return { x: map.x + Number(await l.getAttribute("data-x")), y: map.y + Number(await l.getAttribute("data-y")) };
  };
  // Range and bearing: red (0, 0) to blue (25 m east) is 25 m on 090°.
  await page.getByTestId("map-ruler").click();
  const a = await at("red"), b = await at("blue");
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move((a.x + b.x) / 2, (a.y + b.y) / 2, { steps: 4 });
  await page.mouse.move(b.x, b.y, { steps: 4 });
  await page.mouse.up();
  const readout = await page.getByTestId("map-readout").textContent();
  const m = readout.match(/range ([\d.]+) m · bearing (\d{3})°/);
  assert.ok(m, readout);
  assert.ok(Math.abs(Number(m[1]) - 25) < 2.5, readout);
  assert.ok(Math.abs(Number(m[2]) - 90) <= 4, readout);
  await screenshot(page, "station-ruler");
  await page.keyboard.press("Escape");
  assert.equal(await page.getByTestId("map-readout").textContent(), "");
  // Right click: put the selected boat (red) where the instructor clicked.
  await page.locator('[data-testid="boats-table"] tr[data-boat-id]', { hasText: "red" }).click();
  const spot = { x: a.x - 60, y: a.y - 40 };
  await page.mouse.click(spot.x, spot.y, { button: "right" });
  const title = await page.getByTestId("map-menu").locator(".map-menu-title").textContent();
  const [, ex, ny] = title.match(/(-?\d+) E, (-?\d+) N/).map(Number);
  await page.getByTestId("map-move-boat").click();
  const moved = await server.until((s) => Math.hypot(boatIn(s, "red").position_m.x - ex, boatIn(s, "red").position_m.y - ny) < 3,
                                   "red at the clicked spot");
  assert.ok(boatIn(moved, "red").speed_kn < 1);
  // Spawn a boat there; then two waypoints for a vessel.
  await page.mouse.click(spot.x + 30, spot.y, { button: "right" });
  await page.getByTestId("map-spawn-boat").click();
  await server.until((s) => s.boats.length === 3, "a third boat");
  await page.mouse.click(spot.x, spot.y + 80, { button: "right" });
  await page.getByTestId("map-traffic-here").click();
  await page.mouse.click(spot.x + 100, spot.y + 80, { button: "right" });
  await page.getByTestId("map-traffic-here").click();
  assert.match(await page.getByTestId("traffic-waypoints").inputValue(), /^-?\d+,-?\d+; -?\d+,-?\d+$/);
  // Keyboard: F follows the next boat, Space pauses and resumes, + / - zoom.
  await page.locator("body").click({ position: { x: 5, y: 5 } }).catch(() => {});
  await page.mouse.click(map.x + map.width / 2, map.y + map.height - 30);
  await page.keyboard.press("f");
  assert.notEqual(await page.getByTestId("map-follow").inputValue(), "0");
  await page.keyboard.press(" ");
  await server.until((s) => s.environment.paused, "paused by Space");
  await page.waitForFunction(() => document.querySelector('[data-testid="session-pause"]').dataset.paused === "1");
  await page.keyboard.press(" ");
  await server.until((s) => !s.environment.paused, "resumed by Space");
  await page.keyboard.press("Escape");
  // The scale line is written when the map next draws (on the next State under
  // load), so wait for it rather than read it at once.
  const scale = (re) => page.waitForFunction((src) => new RegExp(src).test(document.querySelector(".map-info").textContent),
                                             re.source, { timeout: 10000 });
  for (let i = 0; i < 25; i++) await page.keyboard.press("+");
  await scale(/800\.00 px\/m/).catch(async () => assert.fail(`zooms in to 1 m across: ${await page.locator(".map-info").textContent()}`));
  for (let i = 0; i < 40; i++) await page.keyboard.press("-");
  await scale(/ 0\.02 px\/m/).catch(async () => assert.fail(`zooms out past 20 km across: ${await page.locator(".map-info").textContent()}`));
  await server.instructor("remove", "boat3").catch(() => {});
  await page.close();
});

test("a weather preset sets the wind and a wind sea from it", async () => {
  const page = await openConsole(browser, server, kToken);
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  await page.getByTestId("preset-rough").click();
  await page.getByTestId("preset-status").getByText("applied").waitFor({ timeout: 10000 });
  await page.getByTestId("preset-status").getByText("Rough sea").waitFor({ timeout: 10000 });
  const s = await server.fresh();
  assert.ok(Math.abs(s.environment.wind.speed_mps * 3600 / 1852 - 25) < 0.01, JSON.stringify(s.environment.wind));
  assert.equal(s.environment.sea.sea_state.wmo_code, 5);
  assert.equal(Math.round(s.environment.sea.sea_state.from_deg), Math.round(s.environment.wind.from_deg));
  // Back to the scenario's weather for the tests below.
  await server.instructor("wind", "--speed-mps", "4", "--from", "250", "--gust-mps", "1", "--gust-period", "10");
  await server.instructor("swell");
  await page.close();
});

test("the sea-state fields show the WMO code's Hs and Tp, and the sea comes from the wind", async () => {
  const page = await openConsole(browser, server, kToken);
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  await page.getByTestId("wind-speed").waitFor();
  // No sea state yet: one made here comes from where the wind comes from.
  await page.waitForFunction(() => document.querySelector("#sea-from").value === "250", null, { timeout: 10000 });
  await page.getByTestId("sea-spectral").check();
  await page.getByTestId("sea-wmo").selectOption("5");
  assert.equal(await page.getByTestId("sea-hs").inputValue(), "3.25");
  assert.equal(await page.getByTestId("sea-tp").inputValue(), "9.00");
  await page.getByTestId("sea-apply").click();
  await page.getByTestId("sea-status").getByText("applied").waitFor({ timeout: 10000 });
  const s = await server.fresh();
  assert.equal(s.environment.sea.sea_state.wmo_code, 5);
  assert.equal(Math.round(s.environment.sea.sea_state.from_deg), 250);
  // The server's echo keeps the fields on the code's values.
  await sleep(1500);
  assert.equal(await page.getByTestId("sea-hs").inputValue(), "3.25");
  assert.equal(await page.getByTestId("sea-tp").inputValue(), "9.00");
  await page.close();
});

test("applying the wind sends back the exact value of every field nobody touched", async () => {
  const page = await openConsole(browser, server, kToken);
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  await page.waitForFunction(() => document.querySelector("#wind-gust").value === "1.9", null, { timeout: 10000 });
  await page.getByTestId("wind-speed").fill("12");
  await page.getByTestId("wind-apply").click();
  await page.getByTestId("wind-status").getByText("applied").waitFor({ timeout: 10000 });
  const w = (await server.fresh()).environment.wind;
  assert.ok(Math.abs(w.speed_mps - 12 / (3600 / 1852)) < 1e-9, `speed ${w.speed_mps}`);
  assert.equal(w.gust_mps, 1.0, "the untouched gusts changed");
  assert.equal(w.from_deg, 250.0);
  assert.equal(w.gust_period_s, 10.0);
  await page.close();
});

test("the plots' legends show the newest values, throttle and helm on their own axes", async () => {
  const drive = spawn(join(bin, "client", "coxswain-helm"),
    ["-q", "-p", String(server.port), "-i", "pat", "-b", "red", "--duration", "12",
     "--autopilot", "0,200", "--speed", "15"], { stdio: "ignore" });
  const page = await openConsole(browser, server, kToken);
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  await page.locator('[data-testid="boats-table"] tr[data-boat-id]', { hasText: "red" }).click();
  await page.mouse.move(2, 2);  // away from the plots: no hover
  // The rpm legend shows a number (uPlot shows "--" without a hover).
  await page.waitForFunction(() => {
    const v = [...document.querySelectorAll(".plot")].find((p) => p.textContent.includes("rpm"))
      ?.querySelectorAll(".u-legend .u-value");
    return v && v.length >= 2 && /^\d+$/.test(v[1].textContent.trim()) && Number(v[1].textContent) > 500;
  }, null, { timeout: 20000 });
  const throttle = page.locator(".plot", { hasText: "Throttle and helm" });
  const values = await throttle.locator(".u-legend .u-value").allTextContents();
  assert.ok(values.length >= 3 && values.slice(1).every((v) => v.trim() !== "--" && v.trim() !== ""), values.join(" | "));
  await screenshot(page, "station-plots");
  drive.kill();
  await page.close();
});

test("a trainee who leaves is shown as gone; joins and leaves are events a late console sees too", async () => {
  const proc = spawn(join(bin, "client", "coxswain-helm"),
    ["-q", "-p", String(server.port), "-i", "tess", "-b", "blue", "--duration", "3", "--autopilot", "25,100"],
    { stdio: "ignore" });
  await new Promise((r) => proc.once("exit", r));
  await server.instructor("wind", "--speed", "6", "--from", "250");
  // This console opens after all of it.
  const page = await openConsole(browser, server, kToken, "late");
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  const events = page.getByTestId("events-list");
  await events.locator("li", { hasText: "trainee tess" }).filter({ hasText: "joined" }).first().waitFor({ timeout: 10000 });
  await events.locator("li", { hasText: "trainee tess" }).filter({ hasText: "left" }).first().waitFor();
  await events.locator("li", { hasText: "wind" }).first().waitFor();
  // Its own arrival is an event too, once.
  await events.locator("li", { hasText: "instructor late" }).filter({ hasText: "joined" }).first().waitFor();
  const blue = page.locator('[data-testid="boats-table"] tr[data-boat-id]', { hasText: "blue" });
  await blue.getByText("tess (left)").waitFor({ timeout: 10000 });
  await page.close();
});

test("a message typed in the console is printed by the real coxswain-helm of that boat", async () => {
  const proc = spawn(join(bin, "client", "coxswain-helm"),
    ["-q", "-p", String(server.port), "-i", "pat", "-b", "red", "--duration", "20", "--autopilot", "0,300", "--speed", "5"],
    { stdio: ["ignore", "pipe", "ignore"] });
  let out = "";
  proc.stdout.on("data", (d) => { out += d; });
  const page = await openConsole(browser, server, kToken);
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  const red = page.locator('[data-testid="boats-table"] tr[data-boat-id]', { hasText: "red" });
  await red.getByText("pat", { exact: true }).waitFor({ timeout: 10000 });
  await red.click();
  await page.getByTestId("helm-message").fill("Tighter turn at the next buoy");
  await page.getByTestId("helm-message-send").click();
  for (let i = 0; i < 100 && !out.includes("Tighter turn"); i++) await sleep(100);
  assert.match(out, /MESSAGE from instructor ines .*: Tighter turn at the next buoy/);
  await page.getByTestId("events-list").locator("li", { hasText: "message to helm" }).first().waitFor();
  assert.equal(await page.getByTestId("helm-message").inputValue(), "", "the field is cleared once sent");
  proc.kill();
  await new Promise((r) => proc.once("exit", r));
  // With no helm on the boat the console says why.
  await page.getByTestId("helm-message").fill("anyone?");
  await page.getByTestId("helm-message-send").click();
  await page.getByTestId("toast-refused").filter({ hasText: "no helm is connected" }).first().waitFor({ timeout: 10000 });
  await page.close();
});

test("boats keep their id, colour and trainee across a scenario load", async () => {
  const page = await openConsole(browser, server, kToken);
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  const row = (name) => page.locator('[data-testid="boats-table"] tr[data-boat-id]', { hasText: name });
  await row("red").waitFor({ timeout: 10000 });
  const before = { id: await row("red").getAttribute("data-boat-id"),
                   colour: await row("red").locator(".swatch").evaluate((e) => getComputedStyle(e).backgroundColor) };
  const sim0 = (await server.state()).sim_time_s;
  // The same boats the other way round, and a third.
  const other = testScenario({ boats: [
    { name: "green", spawn: { x_m: -30.0, y_m: 0.0, heading_deg: 0.0 } },
    { name: "blue", spawn: { x_m: 25.0, y_m: 0.0, heading_deg: 0.0 } },
    { name: "red", spawn: { x_m: 0.0, y_m: 0.0, heading_deg: 0.0 } },
  ] });
  const file = join(server.dir, "other.json");
  writeFileSync(file, JSON.stringify(other));
  await server.instructor("scenario", file);
  await row("green").waitFor({ timeout: 10000 });
  assert.ok((await server.state()).sim_time_s >= sim0);
  assert.equal(await row("red").getAttribute("data-boat-id"), before.id);
  assert.equal(await row("red").locator(".swatch").evaluate((e) => getComputedStyle(e).backgroundColor), before.colour);
  assert.equal(await page.locator('[data-testid="boats-table"] tr[data-boat-id]').count(), 3);
  assert.equal(boatIn(await server.state(), "red").id, Number(before.id));
  await page.close();
});

test("map labels cover no vessel and no other label", async () => {
  // Three boats a few metres apart: the labels must find room around them.
  await server.instructor("spawn", "alpha", "--x", "4", "--y", "2");
  await server.instructor("spawn", "bravo", "--x", "-4", "--y", "2");
  const page = await openConsole(browser, server, kToken);
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  await page.locator(".map-label.boat", { hasText: "bravo" }).waitFor({ timeout: 10000 });
  await sleep(1000);
  const { labels, vessels } = await page.evaluate(() => {
    const map = document.querySelector('[data-testid="map"]').getBoundingClientRect();
    const ls = [...document.querySelectorAll(".map-label")].map((e) => {
      const r = e.getBoundingClientRect();
      return { text: e.textContent, x0: r.left - map.left, y0: r.top - map.top, x1: r.right - map.left, y1: r.bottom - map.top,
               vx: Number(e.dataset.x), vy: Number(e.dataset.y) };
    });
    return { labels: ls, vessels: ls.map((l) => ({ x: l.vx, y: l.vy, name: l.text })) };
  });
  assert.ok(labels.length >= 5, `labels: ${labels.map((l) => l.text).join(", ")}`);
  for (const l of labels) {
    for (const v of vessels) {
      const inside = v.x > l.x0 && v.x < l.x1 && v.y > l.y0 && v.y < l.y1;
      assert.ok(!inside, `label '${l.text}' covers vessel '${v.name}' at ${v.x},${v.y}`);
    }
    for (const m of labels) {
      if (m === l) continue;
      const overlap = l.x0 < m.x1 - 1 && l.x1 > m.x0 + 1 && l.y0 < m.y1 - 1 && l.y1 > m.y0 + 1;
      assert.ok(!overlap, `labels '${l.text}' and '${m.text}' overlap`);
    }
  }
  await screenshot(page, "station-labels");
  await page.close();
});

for (const [w, h] of [[1024, 768], [1600, 1000], [1920, 1080], [2560, 1440]]) {
  test(`the layout holds at ${w}x${h}: a wide map, no control clipped or overlapped`, async () => {
    const page = await openConsole(browser, server, kToken);
    await page.setViewportSize({ width: w, height: h });
    await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
    await page.getByTestId("boats-table").locator("tr[data-boat-id]").first().waitFor({ timeout: 10000 });
    await sleep(800);
    const r = await page.evaluate(() => {
      const box = (e) => e.getBoundingClientRect();
      const map = box(document.querySelector('[data-testid="map"]'));
      const problems = [];
      for (const col of document.querySelectorAll("main > .col")) {
        const c = box(col);
        if (col.scrollWidth > col.clientWidth + 1) problems.push(`${col.className} scrolls sideways (${col.scrollWidth} > ${col.clientWidth})`);
        for (const e of col.querySelectorAll("button, input, select")) {
          const b = box(e);
          if (b.width === 0 || getComputedStyle(e).visibility === "hidden") continue;
          if (b.left < c.left - 1 || b.right > c.right + 1) problems.push(`${e.dataset.testid ?? e.id ?? e.tagName} sticks out of ${col.className}`);
        }
      }
      // Controls of one section never overlap one another.
      for (const sec of document.querySelectorAll("fieldset.section")) {
        const items = [...sec.querySelectorAll("button, input, select")].map((e) => [e, box(e)]).filter(([, b]) => b.width > 0);
        for (let i = 0; i < items.length; i++) for (let j = i + 1; j < items.length; j++) {
          const [a, p] = items[i], [b, q] = items[j];
          if (p.left < q.right - 1 && p.right > q.left + 1 && p.top < q.bottom - 1 && p.bottom > q.top + 1) {
            problems.push(`${a.dataset.testid ?? a.id ?? a.tagName} overlaps ${b.dataset.testid ?? b.id ?? b.tagName}`);
          }
        }
      }
      // The header (with the units) fits the window: nothing off its right edge.
      for (const e of document.querySelectorAll("header button, header select, header span")) {
        const b = box(e);
        if (b.width > 0 && b.right > window.innerWidth + 1) problems.push(`${e.dataset.testid ?? e.className ?? e.tagName} is off the header's right edge`);
      }
      const table = document.querySelector('[data-testid="boats-table"]');
      const tp = table.parentElement.getBoundingClientRect();
      if (table.getBoundingClientRect().right > tp.right + 12) problems.push("the boats table is cut");
      return { mapW: map.width, mapH: map.height, problems };
    });
    assert.deepEqual(r.problems, []);
    assert.ok(r.mapW >= Math.min(0.45 * w, 1000), `map only ${r.mapW} px wide at ${w}x${h}`);
    assert.ok(r.mapH >= 280, `map only ${r.mapH} px high`);
    // A toast never covers the event log.
    await page.getByTestId("wind-speed").fill("999");
    await page.getByTestId("wind-apply").click();
    const toast = page.getByTestId("toast-refused").first();
    await toast.waitFor({ timeout: 10000 });
    const t = await toast.boundingBox();
    const ev = await page.getByTestId("events").boundingBox();
    const covers = t && ev && t.x < ev.x + ev.width && t.x + t.width > ev.x && t.y < ev.y + ev.height && t.y + t.height > ev.y;
    assert.ok(!covers, `a toast covers the events at ${w}x${h}`);
    await screenshot(page, `station-${w}x${h}`);
    await page.close();
  });
}
