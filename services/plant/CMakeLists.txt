add_executable(ddsbot-plant main.cpp plant_node.cpp latency_recorder.cpp)
target_link_libraries(ddsbot-plant PRIVATE ddsbot::node)
ddsbot_warnings(ddsbot-plant)
