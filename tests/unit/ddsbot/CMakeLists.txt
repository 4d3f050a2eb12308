add_executable(test_ddsbot test_restart_policy.cpp test_run_summary.cpp test_line_splitter.cpp
  test_scheduling.cpp test_rss_history.cpp test_child_process.cpp test_graph_render.cpp
  test_sweep.cpp test_shm_cleanup.cpp)
target_link_libraries(test_ddsbot PRIVATE ddsbot::cli GTest::gtest_main)
target_compile_definitions(test_ddsbot PRIVATE DDSBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ddsbot_warnings(test_ddsbot)
gtest_discover_tests(test_ddsbot)
