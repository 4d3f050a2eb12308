#!/usr/bin/env bash
# Quick start: install, build, and run the simulated robot with the default
# config (the course's velocity step, then a short path), print the summary,
# record the run and draw its figures. Extra arguments go to `ddsbot launch`,
# e.g. ./scripts/run.sh --duration 30. The recording and figures go to
# runs/latest (or $DDSBOT_RUN_DIR).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
bin="${BUILD_DIR:-$root/build}/bin"
out="${DDSBOT_RUN_DIR:-$root/runs/latest}"
rc=0
"$bin/ddsbot" launch "$root/config/sim.yaml" --out "$out" --force "$@" || rc=$?
# Plot whatever was recorded, also after Ctrl-C.
if [ -f "$out/recording.tsv" ]; then
  "$bin/ddsbot" plot "$out"
  echo "run.sh: figures in $out (closed_loop.png, path.png, path.gif);" \
    "the animation: file://$out/path.html"
fi
exit "$rc"
