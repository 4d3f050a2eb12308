# Benchmarks: measured on request (./scripts/bench.sh), never part of ctest.
find_package(benchmark REQUIRED)
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE ddsbot_core benchmark::benchmark benchmark::benchmark_main)
ddsbot_warnings(bench_core)
