# The serial gateway: the port, its thread and the node; the link's protocol
# side is the pure ddsbot::uno_link.
add_executable(ddsbot-serial-gateway main.cpp gateway_node.cpp serial_link.cpp serial_port.cpp)
target_link_libraries(ddsbot-serial-gateway PRIVATE ddsbot::uno_link ddsbot::node)
ddsbot_warnings(ddsbot-serial-gateway)
