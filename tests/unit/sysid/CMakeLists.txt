add_executable(test_sysid
  step_data.cpp
  test_identify.cpp
  test_open_loop.cpp
  test_design.cpp
  test_predict.cpp
  test_identified_yaml.cpp)
# ddsbot_sysid_cli for the model-file reader that reads identified.yaml back.
target_link_libraries(test_sysid PRIVATE ddsbot_sysid ddsbot_sysid_cli GTest::gtest_main)
target_compile_definitions(test_sysid PRIVATE DDSBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ddsbot_warnings(test_sysid)
gtest_discover_tests(test_sysid)
