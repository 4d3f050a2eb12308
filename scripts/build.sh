#!/usr/bin/env bash
# Installs what is missing, then configures and builds ddsbot into build/.
# BUILD_DIR and BUILD_TYPE may be set in the environment.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
build_dir=${BUILD_DIR:-$root/build}
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-RelWithDebInfo}" >/dev/null
# Two jobs: the machines this runs on have two cores.
cmake --build "$build_dir" -j "${BUILD_JOBS:-2}"
