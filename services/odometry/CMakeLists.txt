add_executable(ddsbot-odometry main.cpp odometry_node.cpp)
target_link_libraries(ddsbot-odometry PRIVATE ddsbot::node)
ddsbot_warnings(ddsbot-odometry)
