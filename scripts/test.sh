#!/usr/bin/env bash
# Install, build, and run the whole test suite (unit and multi-process).
# Each multi-process test uses its own DDS domain, so ctest runs them in parallel.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
cd "${BUILD_DIR:-$root/build}"
ctest --output-on-failure -j "${TEST_JOBS:-2}" "$@"
