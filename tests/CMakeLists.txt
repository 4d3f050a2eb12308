# Shared by tests and benchmarks: the seed robot.
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/support)
# Test scaffolding that is no part of the product: the velocity estimators'
# trial on a simulated motor (test_core, bench_estimators).
add_library(ddsbot_test_support STATIC support/estimator_trial.cpp)
target_link_libraries(ddsbot_test_support PUBLIC ddsbot::core)
ddsbot_warnings(ddsbot_test_support)
add_subdirectory(architecture)
add_subdirectory(unit)
add_subdirectory(ros2_wire)
add_subdirectory(integration)
if(DDSBOT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
