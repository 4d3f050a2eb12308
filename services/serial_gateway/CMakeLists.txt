# The serial gateway: the link's protocol side is pure (session, stamp
# mapping) and unit-tested; the port, its thread and the node are the shell.
add_library(ddsbot_gateway_link STATIC session.cpp stamp_mapper.cpp command_assembler.cpp)
target_link_libraries(ddsbot_gateway_link PUBLIC ddsbot_core)
target_include_directories(ddsbot_gateway_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/firmware/ddsbot_uno/src)
ddsbot_warnings(ddsbot_gateway_link)

add_executable(ddsbot-serial-gateway main.cpp gateway_node.cpp serial_link.cpp serial_port.cpp)
target_link_libraries(ddsbot-serial-gateway PRIVATE ddsbot_gateway_link ddsbot_common)
ddsbot_warnings(ddsbot-serial-gateway)
