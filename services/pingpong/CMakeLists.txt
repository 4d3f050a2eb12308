add_executable(ddsbot-pingpong main.cpp pingpong_node.cpp)
target_link_libraries(ddsbot-pingpong PRIVATE ddsbot::node)
ddsbot_warnings(ddsbot-pingpong)
