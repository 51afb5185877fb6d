// The README's picture of the replay (docs/img/viewer_map3.png): the page of
// the browser test's 1000-agent Map3 plan, zoomed in, one agent followed
// with its path and goal, another hovered.
//   node readme_screenshot.mjs --page DIR/index.html --out FILE.png
//        [--chromium /usr/bin/chromium] [--time 60] [--follow 608] [--hover ID]
import path from "node:path";
import { pathToFileURL } from "node:url";
import { parseArgs, withBrowser } from "./harness.mjs";

const args = {
  time: "60",
  follow: "608",
  ...parseArgs(process.argv.slice(2), ["page", "out"], "--page DIR/index.html --out FILE.png"),
};

await withBrowser(args.chromium, async (browser) => {
  const page = await browser.newPage();
  await page.setViewport({ width: 1400, height: 860 });
  await page.goto(pathToFileURL(path.resolve(args.page)).href, { waitUntil: "load" });
  await page.waitForFunction(() => window.mapfkcReplay && window.mapfkcReplay.framesDrawn() > 0);
  await page.evaluate(
    (t, id) => {
      window.mapfkcReplay.seek(t);
      window.mapfkcReplay.follow(id);
    },
    Number(args.time),
    Number(args.follow),
  );
  const box = await page.$eval("#canvas", (c) => {
    const b = c.getBoundingClientRect();
    return { x: b.left + b.width / 2, y: b.top + b.height / 2 };
  });
  await page.mouse.move(box.x, box.y);
  await page.mouse.wheel({ deltaY: -700 });
  await new Promise((r) => setTimeout(r, 300));
  // Hover the agent nearest to a point up and to the right of the centre.
  const hover = await page.evaluate(
    (wanted, c) => {
      const replay = window.mapfkcReplay;
      if (wanted != null) return replay.clientPoint(Number(wanted));
      let best = null;
      for (let id = 0; id < replay.agents; ++id) {
        const p = replay.clientPoint(id);
        if (!p || id === replay.followed()) continue;
        const d = Math.hypot(p.x - (c.x + 160), p.y - (c.y - 60));
        if (!best || d < best.d) best = { x: p.x, y: p.y, d };
      }
      return best;
    },
    args.hover,
    box,
  );
  if (hover) await page.mouse.move(hover.x, hover.y);
  await new Promise((r) => setTimeout(r, 300));
  await page.screenshot({
    path: args.out,
    clip: { x: 0, y: 0, width: 1400, height: 620 },
    captureBeyondViewport: false,
  });
});
