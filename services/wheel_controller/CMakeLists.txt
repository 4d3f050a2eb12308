# The node is a library of its own, so that tests/unit/nodes drives it without DDS.
add_library(ddsbot_controller_node STATIC controller_node.cpp)
target_include_directories(ddsbot_controller_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_controller_node PUBLIC ddsbot::node)
ddsbot_warnings(ddsbot_controller_node)

add_executable(ddsbot-wheel-controller main.cpp)
target_link_libraries(ddsbot-wheel-controller PRIVATE ddsbot_controller_node)
ddsbot_warnings(ddsbot-wheel-controller)
