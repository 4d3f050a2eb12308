# ddsbot, the command-line tool: main.cpp dispatches to one file per
# subcommand (commands/); launch/ is the launcher those of them that start
# a graph share. Everything but main is a library, so that the tests reach it.
add_library(ddsbot_cli STATIC
  commands/launch.cpp
  commands/check.cpp
  commands/graph.cpp
  commands/params.cpp
  commands/record.cpp
  commands/sysid.cpp
  commands/design.cpp
  commands/plot.cpp
  commands/bench.cpp
  commands/export.cpp
  commands/recording_input.cpp
  commands/replay.cpp
  commands/teleop.cpp
  commands/set.cpp
  commands/keys.cpp
  commands/security_documents.cpp
  commands/permission_coverage.cpp
  commands/model_file.cpp
  commands/shipped_config.cpp
  commands/sweep.cpp
  commands/sweep_config.cpp
  commands/sweep_metrics.cpp
  commands/sweep_plan.cpp
  commands/sweep_runner.cpp
  commands/sweep_table.cpp
  launch/launcher.cpp
  launch/child_process.cpp
  launch/config_handoff.cpp
  launch/graph_check.cpp
  launch/monitor.cpp
  launch/run_summary.cpp
  launch/recording_summary.cpp
  launch/scheduling.cpp
  launch/shm_cleanup.cpp
  launch/port_tombstones.cpp)
add_library(ddsbot::cli ALIAS ddsbot_cli)
target_include_directories(ddsbot_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The recorder's node library for the recording's export (MCAP -> tables), the
# replayer's for the topics it replays by default.
target_link_libraries(ddsbot_cli PUBLIC ddsbot::node ddsbot::recording_files ddsbot::identification
  ddsbot::figures ddsbot_recorder_node ddsbot_replay_node CLI11::CLI11
  PRIVATE tinyxml2::tinyxml2)
ddsbot_warnings(ddsbot_cli)

add_executable(ddsbot main.cpp)
target_link_libraries(ddsbot PRIVATE ddsbot::cli)
ddsbot_warnings(ddsbot)

# The shipped configs beside the programs (build/config), so that a copied
# build finds them relative to itself (commands/shipped_config.hpp).
add_custom_target(shipped_config ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/config ${PROJECT_BINARY_DIR}/config
  COMMENT "config: copying the shipped configs beside the programs")
