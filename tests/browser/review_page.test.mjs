// The review page of `mapfkc report` in a real browser: Debian's chromium,
// headless, driven through puppeteer-core (which never downloads a browser).
//   node review_page.test.mjs --page DIR/index.html --report R.json
//        [--executed DIR/index.html] [--chromium /usr/bin/chromium] [--screenshot FILE.png]
// Loads the page from file://, checks the verdict and the table against the
// report, clicks the first collision's row and checks the video and the
// page's replay seeked there, sorts and filters the table, and fails on any console error or any
// request that is not a local file. Exit 0 pass, 1 fail.
import fs from "node:fs";
import path from "node:path";
import { pathToFileURL } from "node:url";
import { check, finish, parseArgs, run, watch, withBrowser } from "./harness.mjs";

async function openPage(browser, url, seen) {
  const page = await browser.newPage();
  watch(page, seen);
  await page.setViewport({ width: 1280, height: 900 });
  await page.goto(url, { waitUntil: "load" });
  return page;
}

// Waits for the video's metadata, then reports what the browser made of it.
async function videoState(page) {
  return page.evaluate(async () => {
    const v = document.getElementById("replay");
    if (!v) return null;
    if (v.readyState < 1)
      await new Promise((done) => {
        v.addEventListener("loadedmetadata", done, { once: true });
        v.addEventListener("error", done, { once: true });
        setTimeout(done, 10000);
      });
    return { readyState: v.readyState, duration: v.duration, error: v.error && v.error.code };
  });
}

// Clicks row `index` and waits until the video has seeked and has the frame.
async function clickRowAndSeek(page, index) {
  const row = await page.$(`#v${index}`);
  await row.evaluate((r) => r.scrollIntoView({ block: "center" }));
  const seeked = page.evaluate(
    () =>
      new Promise((done) => {
        const v = document.getElementById("replay");
        v.addEventListener("seeked", () => done(true), { once: true });
        setTimeout(() => done(false), 10000);
      }),
  );
  await row.click();
  const didSeek = await seeked;
  const state = await page.evaluate((i) => {
    const v = document.getElementById("replay");
    const r = document.getElementById(`v${i}`);
    return {
      currentTime: v.currentTime,
      readyState: v.readyState,
      selected: r.classList.contains("selected"),
      others: document.querySelectorAll("#violations tbody tr.selected").length,
      replayTime: window.mapfkcReplay.time(),
      replaySelected: window.mapfkcReplay.selected(),
      lead: parseFloat(v.dataset.leadS),
      from: parseFloat(v.dataset.fromS),
      speed: parseFloat(v.dataset.speed),
    };
  }, index);
  return { didSeek, ...state };
}

async function checkCollisionSeek(page, report) {
  const index = report.violations.findIndex((v) => v.type === "collision");
  check(index >= 0, "the report has a collision to click");
  if (index < 0) return;
  const t = report.violations[index].t_begin;
  const s = await clickRowAndSeek(page, index);
  const expected = Math.max(0, (t - s.lead - s.from) / s.speed);
  check(s.didSeek, "a click on the collision's row seeks the video");
  check(expected > 0.5, `the collision is late enough to see a seek (expected ${expected} s)`);
  check(
    Math.abs(s.currentTime - expected) < 0.05,
    `video currentTime ${s.currentTime.toFixed(3)} s is the collision at ${t} s less ${s.lead} s`,
  );
  check(s.readyState >= 2, `the seeked frame is decoded (readyState ${s.readyState})`);
  check(s.selected && s.others === 1, "the clicked row alone is highlighted");
  // The page's own replay goes there too, with the pair ringed.
  check(Math.abs(s.replayTime - Math.max(0, t - s.lead)) < 1e-9,
    `the replay seeks to ${s.replayTime} s, the collision less ${s.lead} s`);
  const pair = [...report.violations[index].agents].sort((a, b) => a - b);
  check(JSON.stringify(s.replaySelected) === JSON.stringify(pair),
    `the replay rings the pair ${s.replaySelected} (${pair} expected)`);
  // While the contact lasts the pair is ringed as a violation in progress;
  // before it, not.
  const ringed = await page.evaluate(async (times) => {
    const out = [];
    for (const time of times) {
      window.mapfkcReplay.seek(time);
      await new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)));
      out.push(window.mapfkcReplay.active());
    }
    return out;
  }, [t + 0.1, t - 1]);
  check(JSON.stringify(ringed[0]) === JSON.stringify(pair) && !ringed[1].includes(pair[0]),
    `the pair is ringed during the contact (${ringed[0]}), not a second before (${ringed[1]})`);
}

// A thumbnail of the violation sheet selects its row and seeks there too.
async function checkSheetLink(page) {
  const tile = await page.$("a.tile[data-violation]");
  check(tile !== null, "the violation sheet has linked thumbnails");
  if (!tile) return;
  const index = await tile.evaluate((a) => a.dataset.violation);
  await tile.evaluate((a) => a.scrollIntoView({ block: "center" }));
  await tile.click();
  const state = await page.evaluate(
    (i) => ({
      selected: document.getElementById(`v${i}`).classList.contains("selected"),
      hash: location.hash,
    }),
    index,
  );
  check(state.selected && state.hash === "", `its thumbnail selects row ${index} in place`);
}

async function checkSortAndFilter(page, report) {
  const firstRowAfterSort = await page.evaluate(() => {
    const header = document.querySelectorAll("#violations thead th")[4].querySelector("button");
    header.click();
    header.click();
    return document.querySelector("#violations tbody tr[data-index]").dataset.index;
  });
  const latest = report.violations.reduce((best, v, i, all) => {
    const t = (x) => x.t ?? x.t_begin;
    return t(v) > t(all[best]) ? i : best;
  }, 0);
  check(Number(firstRowAfterSort) === latest, "sorting by time, descending, puts the latest first");
  const visible = await page.evaluate(() => {
    document.querySelector('input.class-filter[data-class="contact"]').click();
    return [...document.querySelectorAll("#violations tbody tr[data-index]")].filter(
      (r) => r.dataset.pass === "1",
    ).length;
  });
  const contact = new Set(["collision", "obstacle", "out_of_bounds"]);
  const others = report.violations.filter((v) => !contact.has(v.type)).length;
  check(visible === others, `without contact violations ${visible} rows show (${others} expected)`);
  await page.evaluate(() =>
    document.querySelector('input.class-filter[data-class="contact"]').click(),
  );
}

// The page of a plan `mapfkc execute --repair` wrote from a rotation: its
// costs, a row per repaired agent that seeks the replay, and the cycle's
// cells ringed from the time it closes until its repair begins.
async function checkExecutedPage(browser, file, seen) {
  const page = await openPage(browser, pathToFileURL(path.resolve(file)).href, seen);
  const state = await page.evaluate(() => {
    const summary = document.getElementById("execution-summary");
    const repaired = document.querySelectorAll("#repaired tbody tr[data-t]");
    const cycle = document.querySelector("#deadlocks tbody tr[data-cells]");
    return {
      summary: summary ? summary.textContent : "",
      repaired: repaired.length,
      from: cycle ? parseFloat(cycle.dataset.t) : NaN,
      to: cycle ? parseFloat(cycle.dataset.tEnd) : NaN,
    };
  });
  check(/stretch/.test(state.summary) && /source/.test(state.summary),
    "the executed plan's page gives its costs before and after");
  check(state.repaired > 0, `${state.repaired} repaired agents listed`);
  check(state.to > state.from, `the cycle is ringed from ${state.from} s to ${state.to} s`);
  const ringed = await page.evaluate((from, to) => {
    const replay = window.mapfkcReplay;
    replay.seek((from + to) / 2);
    const during = replay.cyclesRinged();
    replay.seek(to + 1);
    return [during, replay.cyclesRinged()];
  }, state.from, state.to);
  check(ringed[0] === 1 && ringed[1] === 0, `the cycle is ringed while it stands only (${ringed})`);
  const row = await page.$("#repaired tbody tr[data-t]");
  await row.click();
  const seek = await page.evaluate(() => {
    const r = document.querySelector("#repaired tbody tr[data-t]");
    return { t: parseFloat(r.dataset.t), agent: Number(r.dataset.agents), at: window.mapfkcReplay.time(),
      selected: window.mapfkcReplay.selected() };
  });
  check(seek.at <= seek.t + 1e-9 && seek.at >= seek.t - 10,
    `a repaired agent's row seeks the replay to just before ${seek.t} s (at ${seek.at} s)`);
  check(JSON.stringify(seek.selected) === JSON.stringify([seek.agent]), "and selects that agent");
  await page.close();
}

async function main() {
  const args = parseArgs(process.argv.slice(2), ["page", "report"], "--page DIR/index.html --report R.json");
  const report = JSON.parse(fs.readFileSync(args.report, "utf8"));
  const seen = { errors: [], foreign: [] };
  await withBrowser(args.chromium, async (browser) => {
    const page = await openPage(browser, pathToFileURL(path.resolve(args.page)).href, seen);
    const verdict = await page.$eval(".verdict", (e) => e.textContent.trim());
    check(verdict === (report.valid ? "FEASIBLE" : "INFEASIBLE"), `verdict "${verdict}"`);
    const rows = await page.$$eval("#violations tbody tr[data-index]", (r) => r.length);
    check(rows === report.violations.length, `${rows} table rows, the report has ${report.violations.length}`);
    const video = await videoState(page);
    check(video && video.readyState >= 1 && video.duration > 0,
      `the video plays here (readyState ${video?.readyState}, duration ${video?.duration} s)`);
    await checkCollisionSeek(page, report);
    await checkSheetLink(page);
    const zeros = await page.evaluate(() =>
      [window.mapfkcFixed(-0.001, 2), window.mapfkcFixed(-0, 0), window.mapfkcFixed(-0.006, 2)]);
    check(JSON.stringify(zeros) === '["0.00","0","-0.01"]',
      `numbers that round to zero are written without a sign (${zeros})`);
    await checkSortAndFilter(page, report);
    if (args.executed) await checkExecutedPage(browser, args.executed, seen);
    if (args.screenshot) {
      await page.evaluate(() => window.scrollTo(0, 0));
      await page.screenshot({ path: args.screenshot, fullPage: args.full === "1" });
    }
  });
  finish(seen);
}

run(main);
