// The review page's replay in a real browser: Debian's chromium,
// headless, through puppeteer-core, over the page of a large Map3 plan (1000
// agents in the Release build, 250 in the others: tests/browser/CMakeLists.txt).
//   node replay.test.mjs --page DIR/index.html --plan PLAN.json
//        --positions REPLAY_POSITIONS [--chromium /usr/bin/chromium] [--shots DIR]
//        [--kinematic-page DIR2/index.html --kinematic-plan PLAN2.json]
// Checks: the page's positions against the validator's motion model
// (REPLAY_POSITIONS prints them) at sampled times, <= 1e-6 m, on both plans
// (the second with accelerations, turns, late starts and stretched
// segments); the embedded data against the plan's size; load time and frame
// rate; a violation row
// seeks the replay and rings its agents; hover shows an agent's data; a click
// follows it; wheel, drag and "fit"; the type and agent filters and the
// folded rows; the summary at 1400 and 800 px wide (screenshots in --shots).
// Exit 0 pass, 1 fail.
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { pathToFileURL } from "node:url";
import { check, finish, parseArgs, run, watch, withBrowser } from "./harness.mjs";

// Thresholds. The issue asks for a load within 3 s and 30 frames per second
// in headless chromium; the machine this runs on may be shared, so the load
// is the best of three and the frame rate is measured over 3 s of playback,
// each printed beside its assertion.
const kMaxLoadMs = 3000;
const kMinFps = 30;
const kMaxError = 1e-6;

// Times to compare: a fixed pseudo-random sample over the plan and beyond
// its end, and the exact times of some states (boundaries of pieces).
function sampleTimes(plan, end) {
  let seed = 12345;
  const random = () => {
    seed = (seed * 1103515245 + 12345) % 2147483648;
    return seed / 2147483648;
  };
  const times = [0, end, end + 3.5];
  for (let i = 0; i < 40; ++i) times.push(random() * (end + 2));
  for (let i = 0; i < 12; ++i) {
    const agent = plan.agents[Math.floor(random() * plan.agents.length)];
    const state = agent.states[Math.floor(random() * agent.states.length)];
    times.push(state[0]);
  }
  return times;
}

async function checkPositions(page, args, planFile, plan, what) {
  const end = await page.evaluate(() => window.mapfkcReplay.end);
  const times = sampleTimes(plan, end);
  const reference = JSON.parse(
    execFileSync(args.positions, [planFile, ...times.map((t) => t.toPrecision(17))], {
      maxBuffer: 1 << 28,
    }).toString(),
  );
  const mine = await page.evaluate(
    // NaN (absent) as null: NaN does not survive the trip out of the page.
    (ts) =>
      ts.map((t) => Array.from(window.mapfkcReplay.positions(t), (v) => (Number.isNaN(v) ? null : v))),
    reference.times,
  );
  let worst = 0;
  let absentMismatch = 0;
  let absent = 0;
  let compared = 0;
  reference.positions.forEach((ref, k) => {
    for (let i = 0; i < ref.length; ++i) {
      const r = ref[i];
      const m = mine[k][i];
      if (r === null || m === null) {
        if ((r === null) !== (m === null)) absentMismatch += 1;
        else absent += 1;
        continue;
      }
      worst = Math.max(worst, Math.abs(r - m));
      compared += 1;
    }
  });
  check(compared > plan.agents.length * times.length,
    `${what}: ${compared} coordinates compared at ${times.length} times (${absent / 2} absent)`);
  check(absentMismatch === 0, `${what}: agents absent in the page exactly when for the validator`);
  check(worst <= kMaxError,
    `${what}: page positions within ${kMaxError} m of the validator's (worst ${worst})`);
  return { absent };
}

// The kinematic plan's page: its accelerations, turns, late starts and
// stretched segments are all there, and the positions agree.
async function checkKinematic(browser, args) {
  const planText = fs.readFileSync(args["kinematic-plan"], "utf8");
  const plan = JSON.parse(planText);
  let accelerating = 0;
  let turns = 0;
  let stretched = 0;
  for (const agent of plan.agents) {
    for (let k = 0; k + 1 < agent.states.length; ++k) {
      const [ta, xa, ya, ha, va] = agent.states[k];
      const [tb, xb, yb, hb, vb] = agent.states[k + 1];
      const length = Math.hypot(xb - xa, yb - ya);
      if (length > 0 && va !== vb && tb > ta) accelerating += 1;
      if (length === 0 && ha !== hb && tb > ta) turns += 1;
      if (length > 0 && tb > ta && Math.abs(length - 0.5 * (va + vb) * (tb - ta)) > 1e-6) stretched += 1;
    }
  }
  check(accelerating > 100 && turns > 10 && stretched >= 5,
    `the kinematic plan has ${accelerating} accelerating segments, ${turns} turns, ${stretched} stretched`);
  const page = await browser.newPage();
  await page.goto(pathToFileURL(path.resolve(args["kinematic-page"])).href, { waitUntil: "load" });
  await page.waitForFunction(() => window.mapfkcReplay && window.mapfkcReplay.framesDrawn() > 0);
  const { absent } = await checkPositions(page, args, args["kinematic-plan"], plan, "kinematic");
  check(absent > 0, "agents that start late are absent before their first state");
  await page.close();
}

function checkDataSize(html, planBytes) {
  const m = html.match(/<script type="application\/json" id="replay-data">([\s\S]*?)<\/script>/);
  check(m !== null, "the page embeds the replay data");
  if (!m) return;
  const ratio = m[1].length / planBytes;
  check(ratio <= 1.5, `embedded data ${m[1].length} bytes, ${ratio.toFixed(2)}x the plan's JSON`);
}

async function measureFps(page) {
  return page.evaluate(
    () =>
      new Promise((done) => {
        const replay = window.mapfkcReplay;
        replay.seek(replay.begin + 10);
        replay.setRate(1);
        replay.play();
        const drawnBefore = replay.framesDrawn();
        let frames = 0;
        let first = null;
        const count = (now) => {
          if (first === null) first = now;
          frames += 1;
          if (now - first < 3000) requestAnimationFrame(count);
          else {
            const seconds = (now - first) / 1000;
            const drawn = replay.framesDrawn() - drawnBefore;
            replay.pause();
            done({ rafFps: (frames - 1) / seconds, drawnFps: drawn / seconds, seconds });
          }
        };
        requestAnimationFrame(count);
      }),
  );
}

async function settle(page) {
  await page.evaluate(
    () => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))),
  );
}

async function checkSeek(page, lead) {
  // The first folded group opens, its first row is clicked.
  const group = await page.$("#violations tbody tr.group");
  check(group !== null, "repeated violations are folded into a group row");
  if (!group) return;
  const label = await group.evaluate((g) => g.textContent);
  check(/^\S+ \d+ speed jumps at starts/.test(label), `the group row reads "${label.slice(0, 70)}..."`);
  await group.evaluate((g) => g.scrollIntoView({ block: "center" }));
  await group.click();
  const opened = await page.evaluate(() => {
    const key = document.querySelector("#violations tbody tr.group").dataset.key;
    const rows = [...document.querySelectorAll("#violations tbody tr[data-index]")].filter(
      (r) => r.dataset.type + "|" + r.dataset.kind === key,
    );
    return { count: rows.length, shown: rows.filter((r) => !r.hidden).length };
  });
  check(opened.count >= 8 && opened.shown === opened.count, `the group opens: ${opened.shown} rows`);
  // The latest listed violation, found through the agent filter (its few
  // rows are not folded), is clicked.
  const latest = await page.evaluate(() => {
    const rows = [...document.querySelectorAll("#violations tbody tr[data-index]")];
    const row = rows.reduce((a, b) => (parseFloat(b.dataset.t) > parseFloat(a.dataset.t) ? b : a));
    const input = document.getElementById("agent-filter");
    input.value = row.dataset.agents.split(" ")[0];
    input.dispatchEvent(new Event("input"));
    return row.id;
  });
  const row = await page.$(`#${latest}`);
  check(!(await row.evaluate((r) => r.hidden)), "the agent filter shows the row");
  await row.evaluate((r) => r.scrollIntoView({ block: "center" }));
  await row.click();
  await settle(page);
  const s = await page.evaluate((id) => {
    const r = document.getElementById(id);
    const replay = window.mapfkcReplay;
    return {
      t: parseFloat(r.dataset.t),
      type: r.dataset.type,
      agents: r.dataset.agents.split(" ").map(Number),
      time: replay.time(),
      begin: replay.begin,
      selected: replay.selected(),
      playing: replay.playing(),
      rowSelected: r.classList.contains("selected"),
    };
  }, latest);
  await page.evaluate(() => {
    const input = document.getElementById("agent-filter");
    input.value = "";
    input.dispatchEvent(new Event("input"));
  });
  const expected = s.t - lead;
  check(expected > s.begin + 0.5, `the violation at ${s.t} s is later than the lead ${lead} s`);
  check(Math.abs(s.time - expected) < 1e-9, `row click seeks to t - lead = ${expected} (at ${s.time})`);
  check(JSON.stringify(s.selected) === JSON.stringify(s.agents.sort((a, b) => a - b)),
    `the row's agents are selected (${s.selected})`);
  check(!s.playing && s.rowSelected, "the replay is paused and the row highlighted");
  // The selected agent is in the view, and hovering it names this violation
  // as its next one.
  const point = await page.evaluate((id) => {
    document.getElementById("canvas").scrollIntoView({ block: "center" });
    const p = window.mapfkcReplay.clientPoint(id);
    const box = document.getElementById("canvas").getBoundingClientRect();
    const inside = p && p.x >= box.left && p.x <= box.right && p.y >= box.top && p.y <= box.bottom;
    return inside ? p : null;
  }, s.agents[0]);
  check(point !== null, "the violation's agent is inside the view");
  if (!point) return;
  await page.mouse.move(point.x, point.y);
  await settle(page);
  const tip = await page.$eval("#tip", (t) => t.textContent);
  check(tip.includes(`next violation: ${s.type} at ${s.t.toFixed(2)} s`),
    `hovering it names its next violation: ${JSON.stringify(tip)}`);
  // Followed, it offers its rows: a click filters the table to them.
  await page.mouse.click(point.x, point.y);
  await settle(page);
  const button = await page.$("#following button:nth-of-type(2)");
  check(button !== null, "a followed agent with violations offers its rows");
  if (button) {
    await button.click();
    const filtered = await page.evaluate(() => {
      const rows = [...document.querySelectorAll("#violations tbody tr[data-index]")];
      return {
        value: document.getElementById("agent-filter").value,
        shown: rows.filter((r) => !r.hidden).map((r) => r.dataset.agents),
      };
    });
    check(filtered.value === String(s.agents[0]) && filtered.shown.length >= 1 &&
      filtered.shown.every((a) => a.split(" ").includes(String(s.agents[0]))),
      `its ${filtered.shown.length} rows are shown alone`);
    await page.evaluate(() => {
      const input = document.getElementById("agent-filter");
      input.value = "";
      input.dispatchEvent(new Event("input"));
      window.mapfkcReplay.follow(-1);
    });
  }
  await page.mouse.move(0, 0);
}

// A sheet thumbnail whose violation has no row (past the table's cap per
// type; here its row is taken out of the page) shows it in the replay.
async function checkTileWithoutRow(page, lead) {
  // The latest one, so that t - lead is past the plan's start.
  const tile = await page.evaluateHandle(() =>
    [...document.querySelectorAll("a.tile[data-violation]")].reduce(
      (a, b) => (a && parseFloat(a.dataset.t) >= parseFloat(b.dataset.t) ? a : b),
      null,
    ),
  );
  check((await tile.evaluate((a) => a !== null)), "the sheet has linked thumbnails");
  if (!(await tile.evaluate((a) => a !== null))) return;
  const want = await tile.evaluate((a) => {
    document.getElementById("v" + a.dataset.violation)?.remove();
    a.scrollIntoView({ block: "center" });
    return { t: parseFloat(a.dataset.t), agents: a.dataset.agents.split(" ").map(Number) };
  });
  await tile.click();
  await settle(page);
  const got = await page.evaluate(() => ({
    time: window.mapfkcReplay.time(),
    begin: window.mapfkcReplay.begin,
    selected: window.mapfkcReplay.selected(),
    hash: location.hash,
  }));
  check(Math.abs(got.time - Math.max(got.begin, want.t - lead)) < 1e-9 &&
    JSON.stringify(got.selected) === JSON.stringify(want.agents.sort((a, b) => a - b)) &&
    got.hash === "",
    `a thumbnail without a row seeks the replay to ${got.time} s and rings ${got.selected}`);
}

// An agent present and moving at time t, well inside the canvas.
async function pickAgent(page) {
  return page.evaluate(() => {
    const replay = window.mapfkcReplay;
    const box = document.getElementById("canvas").getBoundingClientRect();
    for (const id of Array.from({ length: replay.agents }, (_, i) => i)) {
      const p = replay.clientPoint(id);
      if (p && p.x > box.left + 40 && p.x < box.right - 40 && p.y > box.top + 40 &&
          p.y < box.bottom - 40)
        return { id, x: p.x, y: p.y };
    }
    return null;
  });
}

async function checkHoverFollow(page) {
  await page.evaluate(() => {
    document.getElementById("fit").click();
    window.mapfkcReplay.seek(40);
  });
  await settle(page);
  // Zoom in around the canvas centre with the wheel.
  await page.$eval("#canvas", (c) => c.scrollIntoView({ block: "center" }));
  const canvasBox = await page.$eval("#canvas", (c) => {
    const b = c.getBoundingClientRect();
    return { x: b.left + b.width / 2, y: b.top + b.height / 2 };
  });
  const before = await pickAgent(page);
  await page.mouse.move(canvasBox.x, canvasBox.y);
  await page.mouse.wheel({ deltaY: -600 });
  await settle(page);
  const after = await page.evaluate(
    (id, c) => {
      const p = window.mapfkcReplay.clientPoint(id);
      return p ? Math.hypot(p.x - c.x, p.y - c.y) : null;
    },
    before.id,
    canvasBox,
  );
  const distBefore = Math.hypot(before.x - canvasBox.x, before.y - canvasBox.y);
  check(after !== null && after > 1.5 * distBefore,
    `the wheel zooms in about the cursor (${distBefore.toFixed(1)} -> ${after?.toFixed(1)} px)`);
  // Drag: everything moves by the drag.
  const agent = await pickAgent(page);
  await page.mouse.move(canvasBox.x, canvasBox.y);
  await page.mouse.down();
  await page.mouse.move(canvasBox.x + 30, canvasBox.y + 20, { steps: 4 });
  await page.mouse.up();
  await settle(page);
  const moved = await page.evaluate((id) => window.mapfkcReplay.clientPoint(id), agent.id);
  check(Math.abs(moved.x - agent.x - 30) < 0.5 && Math.abs(moved.y - agent.y - 20) < 0.5,
    `a drag pans the view by (30, 20) px (got ${(moved.x - agent.x).toFixed(2)}, ${(moved.y - agent.y).toFixed(2)})`);
  // A resize keeps a zoomed view's centre and scale (it fits only a fitted
  // view again).
  const relative = (id) =>
    page.evaluate((i) => {
      const p = window.mapfkcReplay.clientPoint(i);
      const b = document.getElementById("canvas").getBoundingClientRect();
      return { dx: p.x - (b.left + b.width / 2), dy: p.y - (b.top + b.height / 2) };
    }, id);
  const beforeResize = await relative(agent.id);
  await page.setViewport({ width: 1200, height: 900 });
  await settle(page);
  await settle(page);
  const afterResize = await relative(agent.id);
  await page.setViewport({ width: 1400, height: 900 });
  await settle(page);
  await settle(page);
  check(Math.abs(afterResize.dx - beforeResize.dx) < 1 && Math.abs(afterResize.dy - beforeResize.dy) < 1,
    `a narrower window keeps the zoomed view (${beforeResize.dx.toFixed(1)}, ${beforeResize.dy.toFixed(1)}) -> ` +
    `(${afterResize.dx.toFixed(1)}, ${afterResize.dy.toFixed(1)}) px from the centre`);
  await page.$eval("#canvas", (c) => c.scrollIntoView({ block: "center" }));
  // Hover.
  const target = await pickAgent(page);
  await page.mouse.move(target.x, target.y);
  await settle(page);
  const tip = await page.evaluate(() => {
    const tipNode = document.getElementById("tip");
    return { hovered: window.mapfkcReplay.hovered(), hidden: tipNode.hidden, text: tipNode.textContent };
  });
  check(tip.hovered === target.id && !tip.hidden, `hovering agent ${target.id} shows its tip`);
  check(tip.text.startsWith(`agent ${target.id}\n`) && /speed \d+\.\d\d m\/s, heading \d+/.test(tip.text) &&
    /goal \(/.test(tip.text) && /(next violation: \w+ at [\d.]+ s|no listed violation ahead)/.test(tip.text),
    `the tip names id, speed, heading, goal and next violation: ${JSON.stringify(tip.text)}`);
  // Click: follow; the followed agent stays at the canvas's centre while it plays.
  await page.mouse.click(target.x, target.y);
  await settle(page);
  check((await page.evaluate(() => window.mapfkcReplay.followed())) === target.id,
    `a click follows agent ${target.id}`);
  await page.evaluate(() => window.mapfkcReplay.play());
  await new Promise((r) => setTimeout(r, 600));
  await page.evaluate(() => window.mapfkcReplay.pause());
  await settle(page);
  const centred = await page.evaluate((id) => {
    const p = window.mapfkcReplay.clientPoint(id);
    const b = document.getElementById("canvas").getBoundingClientRect();
    return { dx: p.x - (b.left + b.width / 2), dy: p.y - (b.top + b.height / 2),
      label: document.getElementById("following").textContent };
  }, target.id);
  check(Math.abs(centred.dx) < 1 && Math.abs(centred.dy) < 1,
    `the followed agent stays in the middle (off by ${centred.dx.toFixed(2)}, ${centred.dy.toFixed(2)} px)`);
  check(centred.label.startsWith(`following agent ${target.id}`), `"${centred.label}" is shown`);
  // Keys: Escape stops following, the arrows step, space plays.
  await page.keyboard.press("Escape");
  const t0 = await page.evaluate(() => window.mapfkcReplay.time());
  await page.keyboard.press("ArrowRight");
  await page.keyboard.down("Shift");
  await page.keyboard.press("ArrowLeft");
  await page.keyboard.up("Shift");
  const keys = await page.evaluate(() => ({
    followed: window.mapfkcReplay.followed(),
    time: window.mapfkcReplay.time(),
  }));
  check(keys.followed === null && Math.abs(keys.time - (t0 + 1 - 10)) < 1e-9,
    `Escape stops following, the arrows step (+1, -10 s: ${t0} -> ${keys.time})`);
  await page.keyboard.press(" ");
  const playingNow = await page.evaluate(() => window.mapfkcReplay.playing());
  await page.keyboard.press(" ");
  check(playingNow && !(await page.evaluate(() => window.mapfkcReplay.playing())),
    "space plays and pauses");
  await page.evaluate((id) => window.mapfkcReplay.follow(id), target.id);
  await page.click("#fit");
  check((await page.evaluate(() => window.mapfkcReplay.followed())) === null, "fit stops following");
  // A finger: a tap on an agent follows it too.
  await page.setViewport({ width: 1400, height: 900, hasTouch: true });
  await settle(page);
  await page.$eval("#canvas", (c) => c.scrollIntoView({ block: "center" }));
  await page.mouse.move(canvasBox.x, canvasBox.y);
  await page.mouse.wheel({ deltaY: -600 });
  await settle(page);
  const tapped = await pickAgent(page);
  await page.touchscreen.tap(tapped.x, tapped.y);
  await settle(page);
  check((await page.evaluate(() => window.mapfkcReplay.followed())) === tapped.id,
    `a tap follows agent ${tapped.id}`);
  await page.click("#fit");
  await page.setViewport({ width: 1400, height: 900 });
  await settle(page);
}

async function checkFilters(page, report) {
  const byType = await page.evaluate(() => {
    const select = document.getElementById("type-filter");
    select.value = "deceleration";
    select.dispatchEvent(new Event("change"));
    const rows = [...document.querySelectorAll("#violations tbody tr[data-index]")];
    const passing = rows.filter((r) => r.dataset.pass === "1");
    const result = { passing: passing.length, allDecel: passing.every((r) => r.dataset.type === "deceleration") };
    select.value = "";
    select.dispatchEvent(new Event("change"));
    return result;
  });
  check(byType.passing > 0 && byType.allDecel, `the type filter keeps ${byType.passing} deceleration rows`);
  // An agent of a row the page lists (the rows are spread over the plan's
  // time, so the report's first violations need not have one).
  const agent = await page.evaluate(() =>
    parseInt(document.querySelector("#violations tbody tr[data-index]").dataset.agents.split(" ")[0], 10));
  const byAgent = await page.evaluate((id) => {
    const input = document.getElementById("agent-filter");
    input.value = String(id);
    input.dispatchEvent(new Event("input"));
    const rows = [...document.querySelectorAll("#violations tbody tr[data-index]")];
    const passing = rows.filter((r) => r.dataset.pass === "1");
    const visible = rows.filter((r) => !r.hidden).length;
    const result = { passing: passing.length, visible,
      allHis: passing.every((r) => r.dataset.agents.split(" ").includes(String(id))) };
    input.value = "";
    input.dispatchEvent(new Event("input"));
    return result;
  }, agent);
  check(byAgent.allHis && byAgent.passing >= 1, `the agent filter keeps agent ${agent}'s ${byAgent.passing} rows`);
  check(byAgent.visible === byAgent.passing, "a few rows of one agent are not folded");
}

// Every summary value inside the viewport and not cut off by its cell.
async function checkSummary(page, width, shot) {
  await page.setViewport({ width, height: 900 });
  await page.evaluate(() => window.scrollTo(0, 0));
  await settle(page);
  const r = await page.evaluate(() => {
    const cells = [...document.querySelectorAll("#summary td, #summary th")];
    const out = [];
    for (const c of cells) {
      const b = c.getBoundingClientRect();
      if (b.left < 0 || b.right > window.innerWidth || b.width <= 0 || c.scrollWidth > c.clientWidth + 1)
        out.push(`${c.textContent.slice(0, 40)} [${b.left.toFixed(0)}, ${b.right.toFixed(0)}]`);
    }
    const values = [...document.querySelectorAll("#summary td.num")].map((c) => c.textContent);
    const cut = [...document.querySelectorAll("#summary .cut")].map((c) => ({
      shown: c.textContent.length,
      title: c.title.length,
    }));
    return { out, cells: cells.length, values, cut, pageWidth: document.documentElement.scrollWidth };
  });
  check(r.out.length === 0, `at ${width} px all ${r.cells} summary cells are in view${r.out.length ? ": " + r.out.join("; ") : ""}`);
  check(r.pageWidth <= width, `at ${width} px the page is ${r.pageWidth} px wide`);
  check(r.values.length >= 8, `the numbers show: ${r.values.join(" | ")}`);
  check(r.cut.length >= 3 && r.cut.every((c) => c.title > c.shown),
    `${r.cut.length} long values are cut with the whole text on hover`);
  if (shot) {
    const summary = await page.$(".summary-section");
    await summary.screenshot({ path: shot });
  }
}

async function main() {
  const args = parseArgs(process.argv.slice(2), ["page", "plan", "positions"],
    "--page DIR/index.html --plan PLAN.json --positions BINARY");
  const planText = fs.readFileSync(args.plan, "utf8");
  const plan = JSON.parse(planText);
  const html = fs.readFileSync(args.page, "utf8");
  const folder = path.dirname(args.page);
  const report = JSON.parse(fs.readFileSync(path.join(folder, "report.json"), "utf8"));
  checkDataSize(html, Buffer.byteLength(planText));
  // `report` says how many violations were found, not how many are listed.
  const said = fs.readFileSync(path.join(path.dirname(args.plan), "report.out"), "utf8");
  check(said.includes(`, ${report.summary.violations} violations;`) &&
    report.summary.violations > report.violations.length,
    `report prints the true count ${report.summary.violations} (${report.violations.length} listed)`);
  check(!fs.existsSync(path.join(folder, "replay.mp4")) && !html.includes("<video"),
    `a ${plan.agents.length}-agent plan gets no video by default`);
  const seen = { errors: [], foreign: [] };
  await withBrowser(args.chromium, async (browser) => {
    const page = await browser.newPage();
    watch(page, seen);
    await page.setViewport({ width: 1400, height: 900 });
    // Three loads: the first of a fresh browser (its renderer starting
    // too) and two more, as a user's open browser loads it; the best must
    // be within the bound, all three are printed.
    const loads = [];
    for (let k = 0; k < 3; ++k) {
      const start = Date.now();
      await page.goto(pathToFileURL(path.resolve(args.page)).href, { waitUntil: "load" });
      await page.waitForFunction(() => window.mapfkcReplay && window.mapfkcReplay.framesDrawn() > 0);
      loads.push(Date.now() - start);
    }
    check(Math.min(...loads) <= kMaxLoadMs,
      `the page loads and draws its first frame in ${loads.join(", ")} ms (first, then reloads)`);
    check((await page.evaluate(() => window.mapfkcReplay.agents)) === plan.agents.length,
      "the replay has every agent");
    await checkPositions(page, args, args.plan, plan, `${plan.agents.length} agents`);
    if (args["kinematic-page"]) await checkKinematic(browser, args);
    const fps = await measureFps(page);
    console.log(`     playback: ${fps.rafFps.toFixed(1)} animation frames/s, ` +
      `${fps.drawnFps.toFixed(1)} replay frames drawn/s over ${fps.seconds.toFixed(1)} s`);
    check(fps.rafFps >= kMinFps && fps.drawnFps >= kMinFps,
      `it plays at ${Math.min(fps.rafFps, fps.drawnFps).toFixed(1)} fps (>= ${kMinFps})`);
    const lead = await page.evaluate(() => window.mapfkcReplay.lead);
    await checkSeek(page, lead);
    await checkTileWithoutRow(page, lead);
    await checkHoverFollow(page);
    await checkFilters(page, report);
    if (args.shots) await page.screenshot({ path: path.join(args.shots, "viewer-1400.png") });
    await checkSummary(page, 1400, args.shots && path.join(args.shots, "summary-1400.png"));
    await checkSummary(page, 800, args.shots && path.join(args.shots, "summary-800.png"));
  });
  finish(seen);
}

run(main);
