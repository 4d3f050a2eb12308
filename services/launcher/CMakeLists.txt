add_library(ddsbot_launcher STATIC
  launcher.cpp
  child_process.cpp
  config_handoff.cpp
  graph_check.cpp
  monitor.cpp
  run_summary.cpp)
target_include_directories(ddsbot_launcher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_launcher PUBLIC ddsbot_common)
ddsbot_warnings(ddsbot_launcher)

add_executable(ddsbot main.cpp)
target_link_libraries(ddsbot PRIVATE ddsbot_launcher)
ddsbot_warnings(ddsbot)
