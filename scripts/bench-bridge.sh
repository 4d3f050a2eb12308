#!/usr/bin/env bash
# The Foxglove bridge's cost (docs/performance.md, the bridge): the lockstep
# speed of the default graph over SIM_S simulated seconds, back to back:
# without the bridge; with it and no client; with it and a client reading
# every topic (Foxglove's own client, tests/live_client); with it and a
# client that subscribes to every topic and then never reads. Every run
# writes its traces (--trace-dir), which the clients' runs need to check
# what they decoded: writing them costs a run some 6 % by itself, so the
# runs without a client write them too. Then, in real time at 100 Hz and
# 1 kHz with a reading client, the latency from a sample's writing to its
# frame handed to the client's socket (the bridge's trace, bridge.csv).
# Usage: ./scripts/bench-bridge.sh [sim_seconds] [BIN]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
sim_s=${1:-300}
bin=${2:-${BUILD_DIR:-$root/build}/bin}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
client="$root/tests/live_client/check_bridge.mjs"
[ -d "$root/tests/live_client/node_modules" ] || { echo "run scripts/install-deps.sh first (npm ci in tests/live_client)" >&2; exit 1; }

# config/sim.yaml as it is, on a port of its own.
cp "$root/config/sim.yaml" "$root/config/robot.yaml" "$root/config/services.yaml" "$work/"
printf '\nbridge: { port: 18890 }\n' >>"$work/sim.yaml"
echo "== lockstep speed over $sim_s simulated s ($bin)"
"$bin/ddsbot" launch "$work/sim.yaml" --domain 207 --duration "$sim_s" \
  --trace-dir "$work/traces_plain" >"$work/plain.log" 2>&1
echo "no bridge:                 $(grep -o 'sim/wall [0-9.]*' "$work/plain.log"), tick p50 $(grep -oP 'lockstep tick: n=\d+ median \K\d+' "$work/plain.log") us"
"$bin/ddsbot" launch "$work/sim.yaml" --live --domain 207 --duration "$sim_s" \
  --trace-dir "$work/traces_live" >"$work/live.log" 2>&1
echo "bridge, no client:         $(grep -o 'sim/wall [0-9.]*' "$work/live.log"), tick p50 $(grep -oP 'lockstep tick: n=\d+ median \K\d+' "$work/live.log") us"
for mode in read slow; do
  node "$client" "$mode" --ddsbot "$bin/ddsbot" --config "$work/sim.yaml" --domain 207 --port 18890 \
    --duration "$sim_s" --trace-dir "$work/traces_$mode" --timeout-ms 3600000 >"$work/$mode.json"
  label=$([ "$mode" = read ] && echo "bridge, a reading client:" || echo "bridge, a client never reading:")
  printf '%-27s sim/wall %s\n' "$label" "$(node -e 'const r=require(process.argv[1]); console.log(r.checks.speed + ", tick p50 " + r.checks.tick_p50_us + " us", r.errors.length ? "(errors: " + r.errors.join("; ") + ")" : "")' "$work/$mode.json")"
done

echo
echo "== sample -> WebSocket frame latency, a reading client, real time (the bridge's trace)"
for period in 0.01 0.001; do
  sed -e "s|^sample_period_s: .*|sample_period_s: $period|" "$root/config/robot.yaml" >"$work/robot_$period.yaml"
  cat >"$work/rt_$period.yaml" <<YAML
robot: $work/robot_$period.yaml
plant: { clock: realtime }
scenario:
  segments:
    - { type: step, duration_s: 1.0e6, velocity_rad_s: 3.0 }
bridge: { port: 18891 }
services: $root/config/services.yaml
YAML
  node "$client" read --ddsbot "$bin/ddsbot" --config "$work/rt_$period.yaml" --domain 209 --port 18891 \
    --duration 10 --trace-dir "$work/rt_$period" --timeout-ms 120000 >"$work/rt_$period.json"
  awk -F, -v hz="$(awk "BEGIN { print 1 / $period }")" 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
    { printf "%5d Hz: %d frames, p50 %.0f us, p99 %.0f us, max %.0f us, %d dropped\n", hz,
      $c["latency_frames"], $c["latency_p50_us"], $c["latency_p99_us"], $c["latency_max_us"], $c["frames_dropped"] }' \
    "$work/rt_$period/bridge.csv"
done
