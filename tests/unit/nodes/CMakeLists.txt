# The services' nodes, each driven with no DDS (NodeIo on a TestBus).
add_executable(test_nodes
  test_controller_node.cpp
  test_odometry_node.cpp
  test_plant_node.cpp
  test_scenario_node.cpp
  test_recorder_node.cpp
  test_gateway_node.cpp
  test_replay_node.cpp
  test_teleop_keys.cpp
  test_ros2_node.cpp)
target_link_libraries(test_nodes PRIVATE ddsbot_controller_node ddsbot_odometry_node
  ddsbot_plant_node ddsbot_scenario_node ddsbot_recorder_node ddsbot_gateway_node
  ddsbot_replay_node ddsbot_teleop_node ddsbot_ros2_node
  ddsbot::recording_files GTest::gtest_main)
ddsbot_warnings(test_nodes)
gtest_discover_tests(test_nodes)
