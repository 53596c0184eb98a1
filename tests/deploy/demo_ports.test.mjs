// deploy/demo.sh with a port taken (issue 13, item 2): it stops at once with
// a clear message naming the ports and starts no helm, so no trainee steers a
// boat on whatever server holds the port. The build step is skipped
// (DEMO_SKIP_BUILD=1, the programs of this build tree) and so are the
// manoeuvres; the ports are held on loopback by this test.
import assert from "node:assert/strict";
import { spawn } from "node:child_process";
import { existsSync, mkdtempSync, readdirSync, rmSync } from "node:fs";
import { createServer } from "node:net";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { after, test } from "node:test";

const source = process.env.COXSWAIN_SOURCE_DIR ?? join(import.meta.dirname, "..", "..");
const bin = process.env.COXSWAIN_BIN_DIR ?? join(source, "build", "release");
const dirs = [];
after(() => { for (const d of dirs) rmSync(d, { recursive: true, force: true }); });

/// A listening socket on a free loopback port (the port someone else holds).
function hold() {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.once("error", reject);
    s.listen(0, "127.0.0.1", () => resolve(s));
  });
}

/// A free port: bound, read, released.
async function freePort() {
  const s = await hold();
  const { port } = s.address();
  await new Promise((r) => s.close(r));
  return port;
}

function demo(env) {
  const out = mkdtempSync(join(tmpdir(), "cox-demo-"));
  dirs.push(out);
  return new Promise((resolve) => {
    const p = spawn("bash", [join(source, "deploy", "demo.sh")], {
      env: { ...process.env, DEMO_SKIP_BUILD: "1", DEMO_SKIP_MANOEUVRES: "1", DEMO_BIN: bin, DEMO_OUT: out,
             DEMO_SECONDS: "20", ...env },
      stdio: ["ignore", "pipe", "pipe"],
    });
    let stdout = "", stderr = "";
    p.stdout.on("data", (d) => { stdout += d; });
    p.stderr.on("data", (d) => { stderr += d; });
    const timer = setTimeout(() => p.kill("SIGKILL"), 60000);
    p.on("exit", (code) => { clearTimeout(timer); resolve({ code, stdout, stderr, out }); });
  });
}

for (const which of ["DEMO_PORT", "DEMO_WEB_PORT"]) {
  test(`with ${which} taken the demo stops with a clear message and starts no helm`, async () => {
    const taken = await hold();
    try {
      const port = taken.address().port;
      const other = await freePort();
      const env = which === "DEMO_PORT" ? { DEMO_PORT: String(port), DEMO_WEB_PORT: String(other) }
                                        : { DEMO_PORT: String(other), DEMO_WEB_PORT: String(port) };
      const r = await demo(env);
      assert.equal(r.code, 1, `exit status ${r.code}\n${r.stdout}\n${r.stderr}`);
      assert.match(r.stderr, new RegExp(`coxswain-server did not start \\(is port ${env.DEMO_PORT} or ${env.DEMO_WEB_PORT} taken\\?`));
      assert.match(r.stderr, /DEMO_PORT/);
      // The server said which address it could not bind.
      assert.match(r.stdout + r.stderr, new RegExp(`cannot listen on 127\\.0\\.0\\.1:${port}: Address already in use`));
      // No console URL, no helm, no channel: nothing of the exercise started.
      assert.doesNotMatch(r.stdout, /coxswain demo is running/);
      const files = readdirSync(r.out);
      assert.ok(!files.some((f) => f.startsWith("helm-") || f.startsWith("channel-")), `started: ${files}`);
      assert.ok(!existsSync(join(r.out, "server.ready")));
    } finally {
      await new Promise((r) => taken.close(r));
    }
  });
}
