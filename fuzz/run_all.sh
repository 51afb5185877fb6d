#!/usr/bin/env bash
# Runs every fuzz target for a bounded time, seeded from samples/ and
# tests/data/. Usage: fuzz/run_all.sh BUILD_DIR SECONDS_EACH
set -euo pipefail
build=${1:-build-fuzz}
seconds=${2:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
work="$root/fuzz-out"
mkdir -p "$work"

seed() {  # seed NAME PATTERN...
  local name=$1; shift
  mkdir -p "$work/$name/corpus"
  for pattern in "$@"; do
    find "$root/samples" "$root/tests/data" "$root/fuzz/seeds" -name "$pattern" -size -256k -exec cp {} "$work/$name/corpus/" \; 2>/dev/null || true
  done
}
seed map '*.map'
seed scen '*.scen'
seed instance '*.json'
seed plan '*.json'
seed plan_stream '*.json'
seed report '*.json'
seed lacam '*.txt'
seed lorr 'lorr_*.json'
seed tracker 'tracker*' '*.scen'
seed libmrp '*.yaml'
seed ccbs '*.xml'
seed aasipp '*.xml'
seed paths '*.txt'
seed validate '*plan*.json' 'validate_*.json'

status=0
for target in "$build"/fuzz/fuzz_*; do
  name=$(basename "$target"); name=${name#fuzz_}
  mkdir -p "$work/$name/crashes"
  echo "fuzz $name: ${seconds}s"
  if ! "$target" "$work/$name/corpus" -max_total_time="$seconds" -max_len=65536 -timeout=10 \
       -artifact_prefix="$work/$name/crashes/" -print_final_stats=1 >"$work/$name/log.txt" 2>&1; then
    echo "fuzz $name: FOUND A FAILURE, see $work/$name/crashes and $work/$name/log.txt"
    status=1
  fi
  grep -E "stat::number_of_executed_units|cov:" "$work/$name/log.txt" | tail -2 || true
done
exit $status
