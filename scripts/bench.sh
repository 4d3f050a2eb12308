#!/usr/bin/env bash
# Measures what the closing notes report, outside the timed tests:
#   - core per-tick costs (Google Benchmark)
#   - Fast DDS's own cost per sample, written and taken in one thread (Google Benchmark)
#   - sysid: identifying a 3 s step, predicting a closed-loop step (Google Benchmark)
#   - ddsbot bench: the DDS round trip, the lockstep tick and speed, the
#     realtime loop at 10 and 1 ms, memory per process (also as a JSON line)
#   - flat memory: RSS at a tenth of a 10-simulated-minute run against its end
#   - the velocity estimators' RMS error (edge timing against the difference quotient)
#   - hardware mode on the simulated Uno: firmware cycles per sample, deadlines
#     missed and the sample -> command delay at 100, 500 and 1000 Hz
#   - the recorder: RSS over an hour of 1 kHz lockstep (RECORDER_SIM_S), the
#     lockstep speed with and without it (scripts/bench-recorder.sh)
#   - the Foxglove bridge: the lockstep speed with and without it and a client
#     (scripts/bench-bridge.sh)
#   - ddsbot-ros2: the latency from a wheel state to odom at a ROS 2 reader,
#     and the lockstep speed with and without it (scripts/bench-ros2.sh)
#   - ddsbot sweep: its throughput with 1 and 2 jobs, against the in-process
#     prediction's bound
# Usage: ./scripts/bench.sh [lockstep_sim_seconds] [realtime_seconds] [memory_sim_seconds]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh" >/dev/null
bin=${BUILD_DIR:-$root/build}/bin
sim_s=${1:-60}
rt_s=${2:-10}
memory_s=${3:-600}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "== core (Google Benchmark)"
"$bin/bench_core" --benchmark_min_time=0.2 2>/dev/null | grep -E '^(BM_|Benchmark|-)'

echo
echo "== Fast DDS per sample, written and taken in one thread (Google Benchmark; the floor under any graph)"
"$bin/bench_dds_floor" 2>/dev/null | grep -E '^(BM_|Benchmark|-)'

echo
echo "== sysid and design (Google Benchmark): a 3 s step identified (goal < 50 ms), a step predicted"
"$bin/bench_identification" --benchmark_min_time=0.2 2>/dev/null | grep -E '^(BM_|Benchmark|-)'

echo
echo "== ddsbot bench: DDS round trip, lockstep tick, realtime loop at 10 ms, 1 kHz against the bare timer, memory"
"$bin/ddsbot" bench --lockstep-s "$sim_s" --realtime-s "$rt_s"

echo
echo "== memory over $memory_s simulated s in lockstep (domain 203)"
"$bin/ddsbot" launch "$root/config/sim.yaml" --domain 203 --duration "$memory_s" >"$work/memory.log"
sed -n '/^memory/,/^\[launch\]/p' "$work/memory.log" | grep -v '^\[launch\]'
# Columns: name, RSS at 10 %, RSS at the end, peak (MiB).
awk '/^memory/ { on = 1; next } /^\[launch\]/ { on = 0 }
     on && NF == 4 { d = $3 - $2; if (d < 0) d = -d; if (d > worst) { worst = d; who = $1 } }
     END { printf "largest change between 10 %% and the end: %.1f MiB (%s)\n", worst, who }' \
  "$work/memory.log"
grep -E "sim/wall" "$work/memory.log"

echo
echo "== velocity estimators on the simulated motor (RMS error against the true speed)"
"$bin/bench_estimators"

echo
echo "== hardware mode on the simulated Uno, 5 s each: firmware cost and the loop's delay"
# config/simavr.yaml at each (sample period, baud): a copy of its robot file
# with the period, the port (in the work folder) and the rate changed.
for case in "0.01 115200" "0.01 1000000" "0.002 1000000" "0.001 1000000"; do
  read -r period baud <<<"$case"
  sed -e "s|^sample_period_s: .*|sample_period_s: $period|" \
      -e "s|^  port: .*|  port: $work/uno|" \
      -e "s|^  baud: .*|  baud: $baud|" "$root/config/simulated_uno.yaml" >"$work/robot_$period.yaml"
  sed -e "s|^robot: .*|robot: $work/robot_$period.yaml|" "$root/config/simavr.yaml" >"$work/simavr.yaml"
  echo "-- period $period s, $baud baud"
  "$bin/ddsbot" launch "$work/simavr.yaml" --domain 204 --duration 5 >"$work/simavr.log" 2>&1 ||
    echo "(run failed: $(tail -1 "$work/simavr.log"))"
  grep -E 'firmware per sample|sample -> command|deadlines missed|behind the wall|fell' \
    "$work/simavr.log" | grep -v '^\[gateway\] link' |
    sed -e 's/^\[simavr\] simulated Uno: .*steps with more than one edge; //'
done

echo
echo "== the recorder: memory over a long 1 kHz recording, and its cost in lockstep speed"
"$root/scripts/bench-recorder.sh" "${RECORDER_SIM_S:-3600}" 300

echo
echo "== the Foxglove bridge: the lockstep speed without it, with a reading client, with one that never reads"
"$root/scripts/bench-bridge.sh" 300

echo
echo "== ddsbot-ros2: wheel state -> odom at a ROS 2 reader, and its cost in lockstep speed"
"$root/scripts/bench-ros2.sh" 60 300

echo
echo "== ddsbot sweep: 8 runs of the default graph (4 gains x 2 seeds), 1 and 2 at a time"
for jobs in 1 2; do
  "$bin/ddsbot" sweep "$root/config/sim.yaml" --set controller.kp_v_s_per_rad=1:1:4 --seeds 2 \
    --jobs "$jobs" --no-figures --domain 205 --out "$work/sweep_$jobs" | tail -1
done
