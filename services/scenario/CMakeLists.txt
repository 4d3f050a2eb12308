# The node is a library of its own, so that tests/unit/nodes drives it without DDS.
add_library(ddsbot_scenario_node STATIC scenario_node.cpp)
target_include_directories(ddsbot_scenario_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_scenario_node PUBLIC ddsbot::node)
ddsbot_warnings(ddsbot_scenario_node)

add_executable(ddsbot-scenario main.cpp)
target_link_libraries(ddsbot-scenario PRIVATE ddsbot_scenario_node)
ddsbot_warnings(ddsbot-scenario)
