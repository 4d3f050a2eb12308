# The node runtime every service runs on: one lifecycle (ServiceMain), NodeIo,
# topic names, IDL <-> core conversion, status, traces.
add_library(ddsbot_node STATIC
  src/convert.cpp
  src/recorded_topics.cpp
  src/topic_tap.cpp
  src/sample_batcher.cpp
  src/lifecycle.cpp
  src/reactor.cpp
  src/node_io.cpp
  src/graph_network.cpp
  src/service_main.cpp
  src/memory_lock.cpp
  src/status_reporter.cpp
  src/csv_trace.cpp
  src/log.cpp
  src/run_id.cpp
  src/service_roster.cpp
  src/tick_digest.cpp
  src/pty_link.cpp
  src/path_claim.cpp
  src/run_registry.cpp
  src/exit_codes.cpp)
add_library(ddsbot::node ALIAS ddsbot_node)
target_include_directories(ddsbot_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_node PUBLIC ddsbot::core ddsbot::config ddsbot::dds ddsbot::msgs
  CLI11::CLI11)
ddsbot_warnings(ddsbot_node)
