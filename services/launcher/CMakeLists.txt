add_library(ddsbot_launcher STATIC
  launcher.cpp
  child_process.cpp
  config_handoff.cpp
  graph_check.cpp
  monitor.cpp
  run_summary.cpp
  recording_summary.cpp
  record_command.cpp
  bench_command.cpp
  scheduling.cpp)
target_include_directories(ddsbot_launcher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(ddsbot_launcher PRIVATE DDSBOT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
target_link_libraries(ddsbot_launcher PUBLIC ddsbot_common ddsbot_recording)
ddsbot_warnings(ddsbot_launcher)

add_executable(ddsbot main.cpp)
target_link_libraries(ddsbot PRIVATE ddsbot_launcher)
ddsbot_warnings(ddsbot)

# `ddsbot sysid` and `ddsbot design`: system identification and controller
# design from recordings (services/sysid), in a library of their own so that
# tests can reach the model-file reader.
add_library(ddsbot_sysid_cli STATIC sysid_command.cpp design_command.cpp model_file.cpp)
target_include_directories(ddsbot_sysid_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_sysid_cli PUBLIC ddsbot_sysid ddsbot_recording ddsbot_config
  CLI11::CLI11)
target_compile_definitions(ddsbot_sysid_cli PRIVATE
  DDSBOT_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/config/sim.yaml")
ddsbot_warnings(ddsbot_sysid_cli)
target_link_libraries(ddsbot PRIVATE ddsbot_sysid_cli)

# `ddsbot plot`: the figures of a recording, with the models laid over it.
add_library(ddsbot_plot_cli STATIC plot_command.cpp)
target_include_directories(ddsbot_plot_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_plot_cli PUBLIC ddsbot_plot ddsbot_sysid_cli ddsbot_common)
ddsbot_warnings(ddsbot_plot_cli)
target_link_libraries(ddsbot PRIVATE ddsbot_plot_cli)
