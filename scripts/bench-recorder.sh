#!/usr/bin/env bash
# The recorder's cost, measured (docs/performance.md, the recorder):
#   - its RSS at 10 %, 50 % and the end of a long lockstep recording at 1 kHz
#     (the default graph with a 1 ms sample period), sampled from /proc once a
#     second, with BIN's recorder (default build/bin; give another build's bin
#     folder to compare)
#   - the lockstep speed of the default graph with and without --out, back to back
# Usage: ./scripts/bench-recorder.sh [sim_seconds_at_1kHz] [speed_sim_seconds] [BIN]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
sim_s=${1:-3600}
speed_s=${2:-300}
bin=${3:-${BUILD_DIR:-$root/build}/bin}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

sed -e "s|^sample_period_s: .*|sample_period_s: 0.001|" "$root/config/robot.yaml" >"$work/robot.yaml"
cat >"$work/graph.yaml" <<YAML
robot: $work/robot.yaml
scenario:
  segments:
    - { type: step, duration_s: 1.0e6, velocity_rad_s: 1.0 }
services: $root/config/services.yaml
YAML
echo "== recorder RSS over $sim_s simulated s of lockstep at 1 kHz ($bin)"
"$bin/ddsbot" launch "$work/graph.yaml" --domain 205 --duration "$sim_s" --out "$work/rec" \
  >"$work/launch.log" 2>&1 &
launcher=$!
: >"$work/rss.txt"
while kill -0 "$launcher" 2>/dev/null; do
  pid=$(pgrep -f "ddsbot-recorder.*$work/rec" | head -1 || true)
  if [ -n "$pid" ]; then
    awk '/^VmRSS/ { print $2 }' "/proc/$pid/status" 2>/dev/null >>"$work/rss.txt" || true
  fi
  sleep 1
done
wait "$launcher" || echo "(the run failed: $(tail -1 "$work/launch.log"))"
awk '{ v[NR] = $1 } END {
  if (NR == 0) { print "no samples"; exit }
  a = int(NR * 0.1); if (a < 1) a = 1; b = int(NR * 0.5); if (b < 1) b = 1
  printf "recorder RSS: %.1f MiB at 10 %%, %.1f MiB at 50 %%, %.1f MiB at the end (%d samples)\n",
         v[a] / 1024, v[b] / 1024, v[NR] / 1024, NR }' "$work/rss.txt"
grep -E 'sim/wall|^recording:' "$work/launch.log" || true
ls -l "$work/rec/" | grep -E 'mcap|tsv|mat' || true

echo
echo "== lockstep speed of config/sim.yaml over $speed_s simulated s, without and with --out"
for out in "" "--out $work/speed"; do
  # shellcheck disable=SC2086
  "$bin/ddsbot" launch "$root/config/sim.yaml" --domain 206 --duration "$speed_s" $out \
    >"$work/speed.log" 2>&1 || true
  echo "$( [ -n "$out" ] && echo "with --out" || echo "without --out"): $(grep -o 'sim/wall [0-9.]*' "$work/speed.log")"
  rm -rf "$work/speed"
done
