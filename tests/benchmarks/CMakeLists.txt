# Benchmarks: measured on request (./scripts/bench.sh), never part of ctest.
find_package(benchmark REQUIRED)
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE ddsbot::core benchmark::benchmark benchmark::benchmark_main)
ddsbot_warnings(bench_core)
add_executable(bench_estimators bench_estimators.cpp)
target_link_libraries(bench_estimators PRIVATE ddsbot::core ddsbot_test_support)
ddsbot_warnings(bench_estimators)
add_executable(bench_identification bench_identification.cpp ${PROJECT_SOURCE_DIR}/tests/unit/identification/step_data.cpp)
target_include_directories(bench_identification PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/identification)
target_link_libraries(bench_identification PRIVATE ddsbot::identification benchmark::benchmark
  benchmark::benchmark_main)
ddsbot_warnings(bench_identification)
add_executable(bench_dds_floor bench_dds_floor.cpp)
target_link_libraries(bench_dds_floor PRIVATE ddsbot::dds ddsbot::msgs ddsbot::config benchmark::benchmark
  benchmark::benchmark_main)
ddsbot_warnings(bench_dds_floor)
