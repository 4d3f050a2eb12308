#!/usr/bin/env bash
# Quick start: install, build, and run the simulated robot with the default
# config (the seed's velocity step, then a short path), print the summary.
# Extra arguments go to `ddsbot launch`, e.g. ./scripts/run.sh --duration 30
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
exec "${BUILD_DIR:-$root/build}/bin/ddsbot" launch "$root/config/sim.yaml" "$@"
