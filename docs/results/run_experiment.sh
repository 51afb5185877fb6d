#!/usr/bin/env bash
# Reproduces the paper's experiment (Section 5) at the scale recorded in
# docs/results.md: three maps, both robot settings, H1/H2/H3 over the paper's
# speed steps, and the fixed-speed baselines. Writes CSVs and plots here.
# Usage: docs/results/run_experiment.sh [path/to/mapfkc [map1|map2|map3 ...]]
# With map names, only those maps run (two shells can then share the work).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mapfkc=${1:-$root/build/mapfkc}
shift $(($# > 0 ? 1 : 0))
only=" $* "
maps=$root/samples/maps

# name map agents instances
runs=(
  "map1 map1.map 30 50"
  "map2 map2.map 100 25"
  "map3 map3.map 200 10"
)
# bench exits 1 when a run is unsolved (e.g. over its time limit): recorded
# in the CSV, not a reason to stop. Exit 2 (bad input) stops the script.
bench() { "$mapfkc" bench "$@" || [ $? -eq 1 ]; }
# setting name, then the model and grid flags of each of the paper's two settings
settings=(
  "v2|--v-max 2 --a-max 1 --d-max 1 --speed-steps 0.1,0.25,0.4,0.5,0.66,1 --fixed-speeds 1,2"
  "v3|--v-max 3 --a-max 1.5 --d-max 1.5 --speed-steps 0.1,0.25,0.5,0.6,1,1.5 --fixed-speeds 1.5,3"
)
for run in "${runs[@]}"; do
  read -r name map agents instances <<<"$run"
  [ "$only" = "  " ] || [[ "$only" == *" $name "* ]] || continue
  for setting in "${settings[@]}"; do
    tag=${setting%%|*}
    flags=${setting#*|}
    csv="$here/${name}_${tag}.csv"
    # A finished setting is kept: delete its CSV to run it again.
    [ -f "$csv" ] && { echo "keeping $csv"; continue; }
    # shellcheck disable=SC2086
    bench --map "$maps/$map" --agents "$agents" --instances "$instances" --seed 1 $flags \
      --heuristics h1,h2,h3 --time-limit 60 --csv "$csv" --plot "$here/${name}_${tag}.png"
  done
done
