#!/usr/bin/env bash
# Reproduces the paper's experiment (Section 5) at the scale recorded in
# docs/results.md: three maps, both robot settings, H1/H2/H3 over the paper's
# speed steps, and the fixed-speed baselines. Writes CSVs and plots here.
# Usage: docs/results/run_experiment.sh [path/to/mapfkc]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mapfkc=${1:-$root/build/mapfkc}
maps=$root/samples/maps

# name map agents instances
runs=(
  "map1 map1.map 30 10"
  "map2 map2.map 40 3"
  "map3 map3.map 40 2"
)
for run in "${runs[@]}"; do
  read -r name map agents instances <<<"$run"
  "$mapfkc" bench --map "$maps/$map" --agents "$agents" --instances "$instances" --seed 1 \
    --v-max 2 --a-max 1 --d-max 1 --speed-steps 0.1,0.25,0.4,0.5,0.66,1 --heuristics h1,h2,h3 \
    --fixed-speeds 1,2 --time-limit 60 --csv "$here/${name}_v2.csv" --plot "$here/${name}_v2.png"
  "$mapfkc" bench --map "$maps/$map" --agents "$agents" --instances "$instances" --seed 1 \
    --v-max 3 --a-max 1.5 --d-max 1.5 --speed-steps 0.1,0.25,0.5,0.6,1,1.5 --heuristics h1,h2,h3 \
    --fixed-speeds 1.5,3 --time-limit 60 --csv "$here/${name}_v3.csv" --plot "$here/${name}_v3.png"
done
