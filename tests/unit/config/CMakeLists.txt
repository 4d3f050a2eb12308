add_executable(test_config_loader test_config_loader.cpp test_param_table.cpp test_effective_config.cpp)
target_link_libraries(test_config_loader PRIVATE ddsbot::config GTest::gtest_main)
# The tests also load the real config/sim.yaml and read docs/configuration.md from the source tree.
target_compile_definitions(test_config_loader PRIVATE DDSBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ddsbot_warnings(test_config_loader)
gtest_discover_tests(test_config_loader)
