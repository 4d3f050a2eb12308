#!/usr/bin/env bash
# Builds the unit tests with AddressSanitizer, LeakSanitizer and UBSan into
# build-sanitize/ and runs them. (The multi-process tests also pass under the
# sanitizers, but their wall-clock margins are sized for optimized builds.)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
build_dir=${SANITIZE_BUILD_DIR:-$root/build-sanitize}
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Debug -DDDSBOT_BUILD_BENCHMARKS=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
tests=(test_core test_config_loader test_node test_ddsbot test_firmware test_uno_link
  test_recording_files test_mcap test_recorder test_identification test_figures test_nodes
  test_architecture)
cmake --build "$build_dir" -j "${BUILD_JOBS:-2}" --target "${tests[@]}"
# Fast DDS 2.9 itself deletes an RTPSReader through a base of another size;
# that report is the library's, not ours.
export ASAN_OPTIONS=detect_leaks=1:new_delete_type_mismatch=0
export UBSAN_OPTIONS=print_stacktrace=1
for test in "${tests[@]}"; do
  echo "== $test (sanitized)"
  "$build_dir/bin/$test" --gtest_brief=1
done
