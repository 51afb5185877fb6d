#!/bin/sh
# The post-processing comparison of docs/results.md: SIPP-MAPFKC (H2, step
# 0.5), the fixed-speed baseline at v_max, and the same fixed-speed plans
# executed with the model (bench's method execute), on Map1-3 in both of
# the paper's settings. Run from the repository's root:
#   docs/results/run_execute.sh [./build/mapfkc]
# then: python3 docs/results/summarize_execute.py docs/results/execute_*.csv
M=${1:-./build/mapfkc}
S=samples/maps
D=docs/results
for setting in "v2 --v-max 2 --a-max 1 --d-max 1 --fixed-speeds 2 --execute-speeds 2" \
               "v3 --v-max 3 --a-max 1.5 --d-max 1.5 --fixed-speeds 3 --execute-speeds 3"; do
  set -- $setting; name=$1; shift
  nice $M bench --map $S/map1.map --agents 30 --instances 50 --seed 1 --speed-steps 0.5 --heuristics h2 "$@" --time-limit 60 -j 1 --csv $D/execute_map1_$name.csv
  nice $M bench --map $S/map2.map --agents 100 --instances 25 --seed 1 --speed-steps 0.5 --heuristics h2 "$@" --time-limit 60 -j 1 --csv $D/execute_map2_$name.csv
  nice $M bench --map $S/map3.map --agents 200 --instances 25 --seed 1 --speed-steps 0.5 --heuristics h2 "$@" --time-limit 60 -j 1 --csv $D/execute_map3_$name.csv
done
