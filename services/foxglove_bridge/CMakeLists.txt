# ddsbot-foxglove-bridge: the node and its WebSocket server as a library (the
# tests drive the node on a test bus), and the program.
add_library(ddsbot_bridge_node STATIC bridge_node.cpp ws_server.cpp scene_messages.cpp
  config_parameters.cpp ${CMAKE_CURRENT_BINARY_DIR}/live_page.cpp)
target_include_directories(ddsbot_bridge_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_bridge_node PUBLIC ddsbot::node ddsbot::foxglove yaml-cpp Threads::Threads
  PRIVATE OpenSSL::SSL OpenSSL::Crypto)
ddsbot_warnings(ddsbot_bridge_node)
# Asio's and websocketpp's own code, inlined into the server, trips the
# strict warnings (a null check GCC cannot follow); the warnings stay on for
# everything else.
set_source_files_properties(ws_server.cpp PROPERTIES COMPILE_OPTIONS
  "-Wno-null-dereference;-Wno-sign-conversion;-Wno-conversion;-Wno-shadow;-Wno-useless-cast;-Wno-old-style-cast;-Wno-double-promotion;-Wno-unused-parameter")

# The page as a string in the program (a raw literal, read at configure time).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/live_page.html DDSBOT_LIVE_PAGE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS live_page.html)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/live_page.cpp.in
  "// Generated from live_page.html by CMake; do not edit.\n"
  "#include \"live_page.hpp\"\n"
  "namespace ddsbot::bridge {\n"
  "const std::string& live_page_html() {\n"
  "  static const std::string page = R\"ddsbot_page(${DDSBOT_LIVE_PAGE})ddsbot_page\";\n"
  "  return page;\n"
  "}\n"
  "}  // namespace ddsbot::bridge\n")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/live_page.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/live_page.cpp COPYONLY)

add_executable(ddsbot-foxglove-bridge main.cpp)
target_link_libraries(ddsbot-foxglove-bridge PRIVATE ddsbot_bridge_node)
ddsbot_warnings(ddsbot-foxglove-bridge)
