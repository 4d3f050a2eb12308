add_library(ddsbot_teleop_node STATIC teleop_node.cpp teleop_keys.cpp terminal.cpp)
target_include_directories(ddsbot_teleop_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_teleop_node PUBLIC ddsbot::node)
ddsbot_warnings(ddsbot_teleop_node)

add_executable(ddsbot-teleop main.cpp)
target_link_libraries(ddsbot-teleop PRIVATE ddsbot_teleop_node)
ddsbot_warnings(ddsbot-teleop)
