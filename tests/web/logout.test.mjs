// Log-out in a real browser against the real server (issue 18 item 12): while
// logged in the tab keeps the instructor token (so a reload stays logged in);
// once the instructor logs out the token is gone from the tab's
// sessionStorage and from the login form, and a reload asks for it again.
import assert from "node:assert/strict";
import { after, before, test } from "node:test";
import { TestServer, kToken, launchBrowser, openConsole } from "./harness.mjs";

let server;
let browser;

before(async () => {
  server = await new TestServer("logout").start();
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

test("logging out removes the instructor token from the tab, and a reload asks for it", async () => {
  const page = await openConsole(browser, server, kToken);
  await page.getByTestId("console").waitFor({ state: "visible", timeout: 20000 });
  // Logged in: the tab holds the token (a reload would log in again).
  assert.equal(await page.evaluate(() => sessionStorage.getItem("cox.token")), kToken);

  await page.getByTestId("logout").click();
  await page.getByTestId("login-token").waitFor({ state: "visible", timeout: 10000 });
  assert.equal(await page.getByTestId("login-token").inputValue(), "", "the token is still in the form");
  assert.equal(await page.evaluate(() => sessionStorage.getItem("cox.token")), null,
               "the token is still in sessionStorage");

  // A reload shows the login form, empty, not the console.
  await page.reload();
  await page.getByTestId("login-token").waitFor({ state: "visible", timeout: 10000 });
  assert.equal(await page.getByTestId("login-token").inputValue(), "");
  assert.equal(await page.getByTestId("console").isVisible(), false);
  assert.deepEqual(page.problems, []);
});
