#!/usr/bin/env bash
# Install, build, and run the whole test suite (unit and multi-process).
# Each multi-process test uses its own DDS domain, so ctest runs them in parallel.
#   ./scripts/test.sh                 the suite
#   ./scripts/test.sh --under-load    the suite with `stress-ng --cpu N` beside it
#                                     (N = the machine's cores): no test may
#                                     depend on an idle machine
# Further arguments go to ctest (e.g. -R Recorder).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
under_load=0
if [ "${1:-}" = "--under-load" ]; then
  under_load=1
  shift
fi
"$root/scripts/build.sh"
cd "${BUILD_DIR:-$root/build}"
if ((under_load)); then
  cores=$(nproc)
  echo "test.sh: stress-ng --cpu $cores beside the suite"
  stress-ng --cpu "$cores" --quiet &
  stress=$!
  trap 'kill $stress 2>/dev/null || true' EXIT
fi
ctest --output-on-failure -j "${TEST_JOBS:-2}" "$@"
