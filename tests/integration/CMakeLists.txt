# Multi-process tests: the real executables, started through the launcher, each
# test on its own DDS domain so that ctest can run them in parallel.
add_executable(ddsbot-test-node test_node/main.cpp)
target_link_libraries(ddsbot-test-node PRIVATE ddsbot::node)
ddsbot_warnings(ddsbot-test-node)

# What a program outside the graph writes to read a topic: the idl/ types and
# Fast DDS defaults, joined through config/fastdds_client.xml.
add_executable(ddsbot-outside-client outside_client/main.cpp)
target_link_libraries(ddsbot-outside-client PRIVATE ddsbot::msgs)
ddsbot_warnings(ddsbot-outside-client)

add_library(ddsbot_launch_harness STATIC launch_harness.cpp)
target_link_libraries(ddsbot_launch_harness PUBLIC GTest::gtest)
target_compile_definitions(ddsbot_launch_harness PUBLIC
  DDSBOT_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  DDSBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ddsbot_warnings(ddsbot_launch_harness)

add_executable(test_integration
  test_closed_loop_step.cpp
  test_path_odometry.cpp
  test_process_failures.cpp
  test_launcher_behaviour.cpp
  test_run_integrity.cpp
  test_restarts.cpp
  test_lifecycle.cpp
  test_command_line.cpp
  test_experiments.cpp
  test_across_hosts.cpp
  test_design_check.cpp
  test_outside_client.cpp
  test_graph.cpp
  test_recording_mcap.cpp
  test_foxglove_bridge.cpp
  test_teleop.cpp
  test_live_tuning.cpp
  test_ros2_wire.cpp
  test_security.cpp
  test_sweep.cpp)
target_link_libraries(test_integration PRIVATE ddsbot_launch_harness ddsbot::recording_files OpenSSL::Crypto
  GTest::gtest_main)
ddsbot_warnings(test_integration)

# Hardware mode on the simulated Uno, in real time: alone, since two simulated
# boards on two cores, or a lockstep run beside one, delay the firmware and
# the graph, and the timings these tests check would be the machine's (a
# 500 Hz step beside a lockstep test measured 0.766 instead of 0.815).
add_executable(test_hardware_integration test_hardware_mode.cpp)
target_link_libraries(test_hardware_integration PRIVATE ddsbot_launch_harness GTest::gtest_main)
ddsbot_warnings(test_hardware_integration)
# Shared memory (dds.transport: automatic and shm): alone, since its tests
# look at the whole of /dev/shm and leave a killed run's files there until
# their next launch.
add_executable(test_shared_memory test_shared_memory.cpp)
target_link_libraries(test_shared_memory PRIVATE ddsbot_launch_harness GTest::gtest_main)
ddsbot_warnings(test_shared_memory)
# The services must be built before these tests can run them.
set(ddsbot_services ddsbot ddsbot-plant ddsbot-wheel-controller ddsbot-odometry
  ddsbot-scenario ddsbot-recorder ddsbot-test-node ddsbot-serial-gateway ddsbot-simavr firmware
  firmware_wrong_version ddsbot-outside-client ddsbot-ros2 ddsbot-ros2-probe)
add_dependencies(test_integration ${ddsbot_services})
add_dependencies(test_hardware_integration ${ddsbot_services})
add_dependencies(test_shared_memory ${ddsbot_services})
# A test that cannot run here (no network namespaces without root) is
# skipped, and ctest says so rather than counting it as passed.
gtest_discover_tests(test_integration PROPERTIES LABELS integration TIMEOUT 120
  SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
gtest_discover_tests(test_shared_memory PROPERTIES LABELS integration TIMEOUT 120 RUN_SERIAL TRUE)
# The label matches -L integration too.
gtest_discover_tests(test_hardware_integration
  PROPERTIES LABELS integration-hardware TIMEOUT 120 RUN_SERIAL TRUE)
