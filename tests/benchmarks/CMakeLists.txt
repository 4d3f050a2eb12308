# Benchmarks: measured on request (./scripts/bench.sh), never part of ctest.
find_package(benchmark REQUIRED)
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE ddsbot_core benchmark::benchmark benchmark::benchmark_main)
ddsbot_warnings(bench_core)
add_executable(bench_estimators bench_estimators.cpp)
target_link_libraries(bench_estimators PRIVATE ddsbot_core)
ddsbot_warnings(bench_estimators)
add_executable(bench_sysid bench_sysid.cpp ${PROJECT_SOURCE_DIR}/tests/unit/sysid/step_data.cpp)
target_include_directories(bench_sysid PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/sysid)
target_link_libraries(bench_sysid PRIVATE ddsbot_sysid benchmark::benchmark
  benchmark::benchmark_main)
ddsbot_warnings(bench_sysid)
