add_executable(ddsbot-wheel-controller main.cpp controller_node.cpp)
target_link_libraries(ddsbot-wheel-controller PRIVATE ddsbot::node)
ddsbot_warnings(ddsbot-wheel-controller)
