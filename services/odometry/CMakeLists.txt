# The node is a library of its own, so that tests/unit/nodes drives it without DDS.
add_library(ddsbot_odometry_node STATIC odometry_node.cpp)
target_include_directories(ddsbot_odometry_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_odometry_node PUBLIC ddsbot::node)
ddsbot_warnings(ddsbot_odometry_node)

add_executable(ddsbot-odometry main.cpp)
target_link_libraries(ddsbot-odometry PRIVATE ddsbot_odometry_node)
ddsbot_warnings(ddsbot-odometry)
