# The node is a library of its own, so that tests/unit/nodes drives it without DDS.
add_library(ddsbot_plant_node STATIC plant_node.cpp latency_recorder.cpp)
target_include_directories(ddsbot_plant_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_plant_node PUBLIC ddsbot::node)
ddsbot_warnings(ddsbot_plant_node)

add_executable(ddsbot-plant main.cpp)
target_link_libraries(ddsbot-plant PRIVATE ddsbot_plant_node)
ddsbot_warnings(ddsbot-plant)
