add_executable(test_node test_command_writers.cpp test_convert.cpp test_reactor.cpp test_run_id.cpp
  test_run_registry.cpp test_sample_batcher.cpp)
target_link_libraries(test_node PRIVATE ddsbot::node GTest::gtest_main)
target_compile_definitions(test_node PRIVATE DDSBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ddsbot_warnings(test_node)
gtest_discover_tests(test_node)
