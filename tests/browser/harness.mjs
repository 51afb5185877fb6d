// What the browser tests share: their arguments, their checks, Debian's
// chromium launched headless for the closed network, and a watch on each
// page for console errors and for requests that leave the page's folder.
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import puppeteer from "puppeteer-core";

/// `--name value` pairs into an object, with chromium's path by default;
/// throws `usage` when one of `required` is missing.
export function parseArgs(argv, required, usage) {
  const args = { chromium: "/usr/bin/chromium" };
  for (let i = 0; i < argv.length; i += 2) args[argv[i].replace(/^--/, "")] = argv[i + 1];
  if (required.some((name) => !args[name])) throw new Error(`usage: ${usage}`);
  return args;
}

const failures = [];

/// Prints one check's line; a failed one makes finish() exit 1.
export function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failures.push(what);
}

// The flags the closed network needs: nothing phones home, no QUIC probes.
const kChromiumFlags = [
  "--no-sandbox",
  "--disable-gpu",
  "--disable-quic",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
];

/// Runs `use(browser)` in a headless chromium with a profile of its own,
/// removed afterwards whatever happens.
export async function withBrowser(chromium, use) {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), "mapfkc-chromium-"));
  const browser = await puppeteer.launch({
    executablePath: chromium,
    headless: true,
    userDataDir: profile,
    args: kChromiumFlags,
  });
  try {
    return await use(browser);
  } finally {
    await browser.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
}

/// Records the page's console errors, page errors and failed requests in
/// seen.errors, and every request that is neither a local file nor a data:
/// URL (the browser's own media-control icons) in seen.foreign.
export function watch(page, seen) {
  page.on("console", (m) => {
    if (m.type() === "error") seen.errors.push(`console: ${m.text()}`);
  });
  page.on("pageerror", (e) => seen.errors.push(`page error: ${e.message}`));
  page.on("request", (r) => {
    if (!/^(file|data):/.test(r.url())) seen.foreign.push(r.url().slice(0, 120));
  });
  page.on("requestfailed", (r) => seen.errors.push(`failed: ${r.url()} ${r.failure()?.errorText}`));
}

/// The last two checks (no errors, no network) and the exit code.
export function finish(seen) {
  check(seen.errors.length === 0, `no console errors${seen.errors.length ? ": " + seen.errors.join("; ") : ""}`);
  check(seen.foreign.length === 0, `no network requests${seen.foreign.length ? ": " + seen.foreign.join(", ") : ""}`);
  if (failures.length) {
    console.log(`${failures.length} check(s) failed`);
    process.exit(1);
  }
  console.log("all checks passed");
}

/// Runs the test's main, any exception a failure.
export function run(main) {
  main().catch((e) => {
    console.error(`error: ${e.stack || e}`);
    process.exit(1);
  });
}
