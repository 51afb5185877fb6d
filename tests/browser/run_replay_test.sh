#!/usr/bin/env bash
# The browser test of the review page's replay, as ctest runs it:
#   run_replay_test.sh MAPFKC_BINARY REPLAY_POSITIONS WORK_DIR [AGENTS]
# Plans AGENTS (default 1000; more than 200) agents on Map3 at fixed speed and
# 150 kinematic ones (about 35 s for 1000 in a Release build; the plans are
# kept in WORK_DIR/cache and reused while the binary is older than them),
# checks both with the validator, gives the first a long,
# hostile planner object and map name, writes its page with `mapfkc report`
# judged with a_max = d_max = 1 (so that the fixed-speed plan has rows to
# click) and the kinematic one's with late starts and stretched segments, and
# drives chromium over them (replay.test.mjs). Exits 77, which ctest shows as
# skipped, when chromium, node or the npm packages (`make deps`) are missing.
set -euo pipefail
binary=$1
positions=$2
work=$3
agents=${4:-1000}
here=$(cd "$(dirname "$0")" && pwd)

. "$here/require_browser.sh"

cache="$work/cache"
mkdir -p "$cache"
plan="$cache/plan-$agents.json"
"$binary" generate map --preset map3 -o "$cache/map3.map" >/dev/null
if [ ! -s "$plan" ] || [ "$binary" -nt "$plan" ]; then
  "$binary" generate instance --map "$cache/map3.map" --agents "$agents" --seed 1 \
    -o "$cache/instance-$agents.json" >/dev/null
  "$binary" plan --instance "$cache/instance-$agents.json" --fixed-speed 2 -o "$cache/plan.tmp.json"
  mv "$cache/plan.tmp.json" "$plan"
fi
# A kinematic plan too (constant accelerations, turns in place), 150 agents.
if [ ! -s "$cache/kinematic.json" ] || [ "$binary" -nt "$cache/kinematic.json" ]; then
  "$binary" generate instance --map "$cache/map3.map" --agents 150 --seed 2 \
    -o "$cache/instance150.json" >/dev/null
  "$binary" plan --instance "$cache/instance150.json" -o "$cache/kinematic.tmp.json"
  mv "$cache/kinematic.tmp.json" "$cache/kinematic.json"
fi
# Every plan a test makes is checked by the validator.
"$binary" validate "$plan" >/dev/null
"$binary" validate "$cache/kinematic.json" >/dev/null

rm -rf "$work/run"
mkdir -p "$work/run"
# A long multi-byte map name and a planner object of long values: the page
# cuts them and keeps the rest on hover.
map_name="map3-$(printf 'é%.0s' $(seq 1 60))-warehouse.map"
cp "$cache/map3.map" "$work/run/$map_name"
node -e '
  const fs = require("fs");
  const [from, to, map] = process.argv.slice(1);
  const plan = JSON.parse(fs.readFileSync(from, "utf8"));
  plan.map = map;
  plan.planner = Object.assign({}, plan.planner, {
    algorithm: "lacam3 (imported) " + "with a very long configuration string ".repeat(130),
    comment: "ünïcödé ".repeat(40),
    search: { nodes: 123456789, options: Array.from({ length: 40 }, (_, i) => "option-" + i) },
  });
  fs.writeFileSync(to, JSON.stringify(plan));
' "$plan" "$work/run/plan.json" "$map_name"
status=0
# --lead 1: the listed violations are all within the first 2.5 s.
"$binary" report "$work/run/plan.json" -o "$work/run/page" --a-max 1 --d-max 1 --lead 1 \
  >"$work/run/report.out" || status=$?
[ "$status" = 1 ] || { echo "mapfkc report exited $status, expected 1"; exit 1; }
cat "$work/run/report.out"

# The kinematic plan with every fifth agent starting 7.25 s late (absent
# before) and a speed changed in every seventh agent's path (a segment the
# validator stretches to join its states): the motion model's other cases.
node -e '
  const fs = require("fs");
  const [from, to, map] = process.argv.slice(1);
  const plan = JSON.parse(fs.readFileSync(from, "utf8"));
  plan.map = map;
  plan.agents.forEach((agent, i) => {
    if (i % 5 === 0) for (const s of agent.states) s[0] += 7.25;
    if (i % 7 === 0) {
      const k = agent.states.findIndex((s, j) => j > 0 && s[4] > 0.5);
      if (k > 0) agent.states[k][4] *= 0.75;
    }
  });
  fs.writeFileSync(to, JSON.stringify(plan));
' "$cache/kinematic.json" "$work/run/kinematic.json" "$map_name"
status=0
"$binary" report "$work/run/kinematic.json" -o "$work/run/kinematic" --video off \
  >/dev/null || status=$?
[ "$status" = 1 ] || { echo "mapfkc report (kinematic) exited $status, expected 1"; exit 1; }

node "$here/replay.test.mjs" --page "$work/run/page/index.html" --plan "$work/run/plan.json" \
  --positions "$positions" --chromium "$chromium" --shots "$work/run" \
  --kinematic-page "$work/run/kinematic/index.html" --kinematic-plan "$work/run/kinematic.json"
