add_executable(test_identification
  step_data.cpp
  test_identify.cpp
  test_open_loop.cpp
  test_design.cpp
  test_predict.cpp
  test_identified_yaml.cpp)
# ddsbot::cli for the model-file reader that reads identified.yaml back, and sysid's command.
target_link_libraries(test_identification PRIVATE ddsbot::identification ddsbot::cli
  GTest::gtest_main)
target_compile_definitions(test_identification PRIVATE DDSBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ddsbot_warnings(test_identification)
gtest_discover_tests(test_identification)
