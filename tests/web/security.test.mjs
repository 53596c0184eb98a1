// The console against the attacks of issue 14, in a real browser: a link
// whose ?ws= points at another host must not carry the instructor's token
// there (typed, or from a tab already logged in) unless the instructor says
// so on the page; recordings download only with the token (the console's
// cookie), and log-out takes it away.
import assert from "node:assert/strict";
import { createServer } from "node:net";
import { after, before, test } from "node:test";
import { TestServer, kToken, launchBrowser, openConsole, screenshot } from "./harness.mjs";

let server;
let browser;
let foreign;            // a stranger's listener on another loopback address
const received = [];    // what each connection to it sent first

before(async () => {
  server = await new TestServer("security").start();
  browser = await launchBrowser();
  foreign = createServer((s) => {
    s.once("data", (d) => received.push(d.toString("latin1")));
    s.on("error", () => {});
  });
  await new Promise((r) => foreign.listen(0, "127.0.0.2", r));
});

after(async () => {
  await browser?.close();
  await server?.stop();
  foreign?.close();
});

const foreignUrl = () => `ws://127.0.0.2:${foreign.address().port}/ws`;
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

test("a link with a foreign ?ws= sends the token nowhere until the instructor confirms", async () => {
  const page = await browser.newPage();
  await page.goto(`${server.url}?ws=${encodeURIComponent(foreignUrl())}`);
  const note = page.getByTestId("login-foreign");
  await note.waitFor({ state: "visible" });
  assert.match(await note.textContent(), /127\.0\.0\.2:\d+.*token would be sent there/);
  await page.getByTestId("login-token").fill(kToken);
  await page.getByTestId("login-instructor").click();
  await page.getByTestId("login-message").getByText("confirm").waitFor();
  await sleep(1000);
  assert.equal(received.length, 0, `the page connected to the foreign host: ${received[0]}`);
  await screenshot(page, "security-foreign-ws");
  // Said explicitly on the page: then, and only then, it goes there.
  await page.getByTestId("login-foreign-confirm").click();
  for (let i = 0; i < 50 && received.length === 0; i++) await sleep(100);
  assert.ok(received.length > 0, "the confirmed login never connected");
  assert.match(received[0], /GET \/ws HTTP\/1\.1/);
  await page.close();
});

test("a tab already logged in does not follow a foreign ?ws= on its own", async () => {
  received.length = 0;
  const page = await openConsole(browser, server, kToken);
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  // The same tab (its sessionStorage keeps the login) opens the stranger's link.
  await page.goto(`${server.url}?ws=${encodeURIComponent(foreignUrl())}`);
  await page.getByTestId("login-foreign").waitFor({ state: "visible" });
  await sleep(1000);
  assert.equal(received.length, 0, `the logged-in tab connected to the foreign host: ${received[0]}`);
  await page.close();
});

test("recordings download with the console's login only, and log-out ends it", async () => {
  await server.instructor("record", "start", "--name", "secret");
  await sleep(1500);
  await server.instructor("record", "stop");
  const status = (page) => page.evaluate(async () => (await fetch("recordings/secret.coxrec")).status);
  const observer = await openConsole(browser, server, null);
  await observer.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  assert.equal(await status(observer), 401, "an observer downloaded a recording");
  await observer.close();
  const page = await openConsole(browser, server, kToken);
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  // The recordings panel's link is what the instructor clicks.
  const link = page.locator('a[href="recordings/secret.coxrec"]');
  await link.waitFor({ timeout: 20000 });
  assert.equal(await status(page), 200);
  const head = await page.evaluate(async () => {
    const r = await fetch("recordings/secret.coxrec");
    return new TextDecoder().decode((await r.arrayBuffer()).slice(0, 6));
  });
  assert.equal(head, "COXREC");
  await page.getByTestId("logout").click();
  assert.equal(await status(page), 401, "the download still worked after log-out");
  assert.equal(await page.evaluate(() => sessionStorage.getItem("cox.token")), null);
  await page.close();
});
