#!/usr/bin/env bash
# Measures what the closing notes report, outside the timed tests:
#   - core per-tick costs (Google Benchmark)
#   - lockstep speed of the default graph (simulated s per wall s), time until
#     every service is ready, resident memory per process
#   - state -> command round trip in realtime mode (median, p99)
# Usage: ./scripts/bench.sh [lockstep_sim_seconds] [realtime_seconds]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh" >/dev/null
bin=${BUILD_DIR:-$root/build}/bin
sim_s=${1:-60}
rt_s=${2:-10}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "== core (Google Benchmark)"
"$bin/bench_core" --benchmark_min_time=0.2 2>/dev/null | grep -E '^(BM_|Benchmark|-)'

echo
echo "== lockstep, default graph, $sim_s simulated s, 3 runs (domain 201)"
for i in 1 2 3; do
  DDSBOT_DOMAIN_ID=201 "$bin/ddsbot" launch "$root/config/sim.yaml" --duration "$sim_s" >"$work/lockstep$i.log"
  grep -E "sim/wall|after launch" "$work/lockstep$i.log" | tr '\n' ' '
  echo
done
echo "memory (last run):"
sed -n '/^memory/,/^\[launch\]/p' "$work/lockstep3.log" | grep -v '^\[launch\]'

echo
echo "== realtime, default graph, $rt_s s (domain 202)"
sed -e "s|^robot: robot.yaml|robot: $root/config/robot.yaml|" \
    -e 's|^  clock: lockstep .*|  clock: realtime|' "$root/config/sim.yaml" >"$work/realtime.yaml"
DDSBOT_DOMAIN_ID=202 "$bin/ddsbot" launch "$work/realtime.yaml" --duration "$rt_s" >"$work/realtime.log"
grep -E 'round trip|sim/wall' "$work/realtime.log"
