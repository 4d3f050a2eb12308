add_executable(ddsbot-scenario main.cpp scenario_node.cpp)
target_link_libraries(ddsbot-scenario PRIVATE ddsbot::node)
ddsbot_warnings(ddsbot-scenario)
