# The serial gateway: the node (a library, so that tests/unit/nodes drives it
# with a fake link), the port and its thread; the link's protocol side is the
# pure ddsbot::uno_link.
add_library(ddsbot_gateway_node STATIC gateway_node.cpp serial_link.cpp serial_port.cpp)
target_include_directories(ddsbot_gateway_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_gateway_node PUBLIC ddsbot::uno_link ddsbot::node)
ddsbot_warnings(ddsbot_gateway_node)

add_executable(ddsbot-serial-gateway main.cpp)
target_link_libraries(ddsbot-serial-gateway PRIVATE ddsbot_gateway_node)
ddsbot_warnings(ddsbot-serial-gateway)
