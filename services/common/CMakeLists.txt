# What every service shell shares: topic names, IDL <-> core conversion, the
# service lifecycle and its command line, status reporting, CSV traces.
add_library(ddsbot_common STATIC
  src/convert.cpp
  src/lifecycle.cpp
  src/reactor.cpp
  src/node_io.cpp
  src/service_main.cpp
  src/memory_lock.cpp
  src/status_reporter.cpp
  src/csv_trace.cpp
  src/log.cpp
  src/run_id.cpp
  src/service_roster.cpp
  src/tick_digest.cpp
  src/pty_link.cpp
  src/path_claim.cpp)
target_include_directories(ddsbot_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_common PUBLIC ddsbot_core ddsbot_config ddsbot_dds ddsbot_msgs CLI11::CLI11)
ddsbot_warnings(ddsbot_common)
