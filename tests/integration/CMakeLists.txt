# Multi-process tests: the real executables, started through the launcher, each
# test on its own DDS domain so that ctest can run them in parallel.
add_executable(ddsbot-test-node test_node/main.cpp)
target_link_libraries(ddsbot-test-node PRIVATE ddsbot_common)
ddsbot_warnings(ddsbot-test-node)

add_executable(test_integration
  launch_harness.cpp
  test_closed_loop_step.cpp
  test_path_odometry.cpp
  test_process_failures.cpp
  test_launcher_behaviour.cpp
  test_run_integrity.cpp
  test_restarts.cpp
  test_lifecycle.cpp
  test_command_line.cpp
  test_hardware_mode.cpp)
target_link_libraries(test_integration PRIVATE GTest::gtest_main)
target_compile_definitions(test_integration PRIVATE
  DDSBOT_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  DDSBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ddsbot_warnings(test_integration)
# The services must be built before these tests can run them.
add_dependencies(test_integration ddsbot ddsbot-plant ddsbot-wheel-controller ddsbot-odometry
  ddsbot-scenario ddsbot-test-node ddsbot-serial-gateway ddsbot-simavr firmware
  firmware_wrong_version)
gtest_discover_tests(test_integration PROPERTIES LABELS integration TIMEOUT 120)
