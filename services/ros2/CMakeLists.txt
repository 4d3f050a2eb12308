# ddsbot-ros2: the node, its conversions and its ROS 2 participant as a
# library (the tests drive the node on a test bus with a fake ROS 2 side),
# and the program.
add_library(ddsbot_ros2_node STATIC ros2_node.cpp ros2_messages.cpp ros2_names.cpp
  ros2_participant.cpp)
target_include_directories(ddsbot_ros2_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_ros2_node PUBLIC ddsbot::node ddsbot::ros2_msgs)
ddsbot_warnings(ddsbot_ros2_node)

add_executable(ddsbot-ros2 main.cpp)
target_link_libraries(ddsbot-ros2 PRIVATE ddsbot_ros2_node)
ddsbot_warnings(ddsbot-ros2)
