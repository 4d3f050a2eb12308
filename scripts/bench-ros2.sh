#!/usr/bin/env bash
# ddsbot-ros2's figures (docs/performance.md, ROS 2): the latency from a
# wheel state's writing to its tick's odom arriving at an outside ROS 2
# reader (tests/ros2_wire's probe), in real time at 100 Hz over RT_S
# seconds, median, p99 and max, and the part of it inside ddsbot (to the
# odom's writing, ros2.csv); then the lockstep speed of the default graph
# over SIM_S simulated seconds, back to back: without --ros2, with it and
# no ROS 2 reader, with it and a probe reading every ROS 2 topic (on the
# same cores, writing what it reads to CSV files).
# Usage: ./scripts/bench-ros2.sh [rt_seconds] [sim_seconds] [BIN]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
rt_s=${1:-60}
sim_s=${2:-300}
bin=${3:-${BUILD_DIR:-$root/build}/bin}
work=$(mktemp -d)
probe_pid=
trap '[ -n "$probe_pid" ] && kill "$probe_pid" 2>/dev/null; rm -rf "$work"' EXIT

start_probe() {  # OUT_DIR: a probe on ROS 2 domain 211, until stopped
  "$bin/ddsbot-ros2-probe" --domain 211 --namespace /ddsbot --localhost --raw-count 0 \
    --out "$1" >"$1.log" 2>&1 &
  probe_pid=$!
}
stop_probe() { kill -TERM "$probe_pid"; wait "$probe_pid" || true; probe_pid=; }

# p50, p99 and max of the numbers on stdin, in us.
percentiles() {
  sort -n | awk '{ v[NR] = $1 } END {
    if (NR == 0) { print "no samples"; exit }
    printf "%d samples, p50 %.0f us, p99 %.0f us, max %.0f us\n", NR, v[int(NR * 0.5 + 0.5)],
      v[int(NR * 0.99 + 0.5)], v[NR] }'
}

cp "$root/config/robot.yaml" "$root/config/services.yaml" "$work/"
cat >"$work/rt.yaml" <<YAML
robot: robot.yaml
plant: { clock: realtime }
scenario:
  segments:
    - { type: step, duration_s: 1.0e6, velocity_rad_s: 3.0 }
ros2: { domain_id: 211, discovery: localhost }
services: services.yaml
YAML
echo "== wheel state -> odom at a ROS 2 reader, real time, 100 Hz, $rt_s s ($bin)"
start_probe "$work/probe_rt"
"$bin/ddsbot" launch "$work/rt.yaml" --domain 210 --duration "$rt_s" --ros2 --trace-dir "$work/rt" \
  >"$work/rt.log" 2>&1
stop_probe
# ros2.csv: stamp_ns, odometry_seq, state_written_ns, odom_written_ns;
# the probe's odom.csv: arrival_ns, source_ns, sec, nanosec, ...
awk -F, 'FNR == 1 { next } NR == FNR { written[$1] = $3; next }
  { stamp = sprintf("%.0f", $3 * 1e9 + $4); if (stamp in written && written[stamp] > 0)
      print ($1 - written[stamp]) / 1000 }' "$work/rt/ros2.csv" "$work/probe_rt/odom.csv" |
  { printf 'at the reader:      '; percentiles; }
awk -F, 'FNR == 1 || $3 == 0 { next } { print ($4 - $3) / 1000 }' "$work/rt/ros2.csv" |
  { printf 'to the odom write:  '; percentiles; }

cp "$root/config/sim.yaml" "$work/sim.yaml"
printf '\nros2: { domain_id: 211, discovery: localhost }\n' >>"$work/sim.yaml"
echo
echo "== lockstep speed over $sim_s simulated s"
"$bin/ddsbot" launch "$work/sim.yaml" --domain 212 --duration "$sim_s" >"$work/plain.log" 2>&1
echo "without ddsbot-ros2:           $(grep -o 'sim/wall [0-9.]*' "$work/plain.log")"
"$bin/ddsbot" launch "$work/sim.yaml" --domain 212 --duration "$sim_s" --ros2 >"$work/alone.log" 2>&1
echo "with it, no ROS 2 reader:      $(grep -o 'sim/wall [0-9.]*' "$work/alone.log")"
start_probe "$work/probe_lockstep"
"$bin/ddsbot" launch "$work/sim.yaml" --domain 212 --duration "$sim_s" --ros2 >"$work/ros2.log" 2>&1
stop_probe
echo "with it, a ROS 2 reader:       $(grep -o 'sim/wall [0-9.]*' "$work/ros2.log")"
