#!/usr/bin/env bash
# The Foxglove bridge's cost (docs/performance.md, the bridge): the lockstep
# speed of the default graph over SIM_S simulated seconds, back to back:
# without the bridge; with it and a client reading every topic (Foxglove's
# own client, tests/live_client); with it and a client that subscribes to
# every topic and then never reads.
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
"$bin/ddsbot" launch "$work/sim.yaml" --domain 207 --duration "$sim_s" >"$work/plain.log" 2>&1
echo "no bridge:                 $(grep -o 'sim/wall [0-9.]*' "$work/plain.log")"
for mode in read slow; do
  node "$client" "$mode" --ddsbot "$bin/ddsbot" --config "$work/sim.yaml" --domain 207 --port 18890 \
    --duration "$sim_s" --trace-dir "$work/traces_$mode" --timeout-ms 3600000 >"$work/$mode.json"
  label=$([ "$mode" = read ] && echo "bridge, a reading client:" || echo "bridge, a client never reading:")
  printf '%-27s sim/wall %s\n' "$label" "$(node -e 'const r=require(process.argv[1]); console.log(r.checks.speed, r.errors.length ? "(errors: " + r.errors.join("; ") + ")" : "")' "$work/$mode.json")"
done
