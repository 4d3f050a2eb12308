add_executable(test_launcher_units test_restart_policy.cpp test_run_summary.cpp test_line_splitter.cpp
  test_scheduling.cpp
  test_rss_history.cpp test_child_process.cpp)
target_link_libraries(test_launcher_units PRIVATE ddsbot_launcher GTest::gtest_main)
target_compile_definitions(test_launcher_units PRIVATE DDSBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ddsbot_warnings(test_launcher_units)
gtest_discover_tests(test_launcher_units)
