#!/usr/bin/env bash
# The bytes every command writes, from two binaries: a move that should
# change no output (a refactoring, a new part) is checked by running this
# with the binary before and after it. Each command of the battery below
# runs with both on the same inputs (the tree's samples and test data); its
# output files, its stdout and stderr and its exit code are compared. The
# only figures allowed to differ are the machine's: runtime and processor
# seconds (stripped before comparing), and the bench CSV's runtime_s column.
#
#   docs/bench/compare_outputs.sh OLD/mapfkc NEW/mapfkc [WORK_DIR]
#
# Prints one line per file that differs and exits 1 if any does, else says
# how many files agree and exits 0. About a minute of two cores.
set -eu
[ $# -ge 2 ] || { echo "usage: $0 OLD_MAPFKC NEW_MAPFKC [WORK_DIR]" >&2; exit 2; }
old=$(realpath "$1")
new=$(realpath "$2")
work=${3:-$(mktemp -d)}
src=$(realpath "$(dirname "$0")/../..")

battery() {  # MAPFKC OUT
  local M=$1 O=$2
  rm -rf "$O"
  mkdir -p "$O"
  cd "$O"
  local S=$src D=$src/tests/data
  local I=$D/import E=$D/execute
  local robot="--radius 0.5 --v-max 2 --a-max 1 --d-max 1 --turn-time 1"
  local tracker="--map $I/lorr.map --scen $I/lorr-even-1.scen"
  local planviz=$I/planviz
  run() {  # NAME ARGS...: the command's stdout, stderr and exit code kept
    local name=$1
    shift
    set +e
    "$M" "$@" > "$name.out" 2> "$name.err"
    echo "$name $?" >> exit_codes.txt
    set -e
  }
  run gen_map generate map --preset map1 -o map1.map
  run gen_inst generate instance --map $S/samples/maps/map2.map --agents 60 --seed 7 -o inst.json
  run gen_wide generate instance --map $S/samples/maps/map2.map --agents 20 --seed 3 --radius 0.7 \
    -o wide.json
  run plan plan --instance inst.json -o plan.json --speed-step 0.5
  run plan_fixed plan --instance inst.json -o plan_fixed.json --fixed-speed 1
  run plan_wide plan --instance wide.json -o plan_wide.json
  run validate validate plan.json --report report.json
  run validate_model validate plan_fixed.json --format json --radius 0.6 --a-max 0.8
  run validate_many validate plan.json plan_fixed.json --junit junit.xml
  run diff diff plan.json plan_fixed.json
  run lacam convert --import lacam $I/lacam_oriented.txt --map $I/lorr.map -o lacam.json
  run tracker convert --import tracker $I/tracker.txt $tracker -o tracker.json
  run tracker_csv convert --import tracker $I/tracker.csv $tracker -o tracker_csv.json
  run tracker_collide validate --import tracker $I/tracker_collide.txt $tracker --format json
  run eecbs convert --import eecbs $I/eecbs/paths.txt --map $I/import_grid.map -o eecbs.json
  run libmrp convert --import libmrp $I/libmrp/schedule.yaml --map $I/libmrp/input.yaml -o libmrp.json
  run ccbs convert --import ccbs $I/ccbs/log.xml --map $I/ccbs/map.xml -o ccbs.json
  run aasipp convert --import aasipp $I/aasipp/log.xml -o aasipp.json
  run aasipp_bad convert --import aasipp $I/aasipp/bad_number.xml -o refused.json
  run lorr convert --import lorr $I/lorr_2024.json --map $I/lorr.map -o lorr.json
  run lorr_tasks validate --import lorr $planviz/warehouse_small_2026.json \
    --map $planviz/warehouse_small.map --format json
  run execute execute plan_fixed.json -o executed.json $robot
  run execute_delays execute plan_fixed.json -o delayed.json --delay 0.3,2 --seed 9 $robot --stats json
  run execute_fixed execute plan_fixed.json -o fixed_order.json --passing fixed $robot --stats text
  run execute_rotation execute --import lacam $E/rotation.txt --map $E/open4.map $robot \
    -o rotation.json --repair
  run execute_lacam3 execute --import lacam $E/lacam3_open8.txt --map $E/open8.map $robot \
    -o lacam3.json --repair --delay 0.2,3 --seed 4
  run execute_bad_flag execute plan_fixed.json --seed 0x10 -o refused.json
  run report report lacam3.json -o page
  run report_lorr report --import lorr $planviz/warehouse_small_2024.json \
    --map $planviz/warehouse_small.map -o page_lorr
  run frame render plan.json --at 12.5 -o frame.png
  run heatmap heatmap plan.json -o heatmap.png
  run chart chart plan.json -o chart.png
  run bench bench --map $S/samples/maps/map1.map --agents 10 --instances 2 --seed 3 \
    --speed-steps 0.5 --heuristics h2 --fixed-speeds 1 --csv bench.csv
}

# The machine's figures: seconds of runtime and processor time in the
# summary lines and --stats JSON, and the bench CSV's runtime_s column.
machine_free() {  # FILE
  case "$1" in
    */bench.csv) cut -d, -f1-9,11- "$1" ;;
    *.out | *.err | *.json)
      sed -E 's/(runtime|processor|planner time) [0-9.]+ s/\1 _ s/g;
              s/"(runtime_s|cpu_s)": [0-9.e+-]+/"\1": _/g' "$1" ;;
    *) cat "$1" ;;
  esac
}

battery "$old" "$work/old"
battery "$new" "$work/new"
cd "$work"
differ=0
same=0
while IFS= read -r file; do
  if [ ! -f "new/$file" ]; then
    echo "only before: $file"
    differ=$((differ + 1))
  elif cmp -s <(machine_free "old/$file") <(machine_free "new/$file"); then
    same=$((same + 1))
  else
    echo "differs: $file"
    differ=$((differ + 1))
  fi
done < <(cd old && find . -type f | sort)
while IFS= read -r file; do
  [ -f "old/$file" ] || { echo "only after: $file"; differ=$((differ + 1)); }
done < <(cd new && find . -type f | sort)
if [ "$differ" -gt 0 ]; then
  echo "$differ files differ, $same agree (outputs in $work)"
  exit 1
fi
echo "all $same files agree (outputs in $work)"
