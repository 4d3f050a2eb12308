add_executable(test_uno_link test_stamp_mapper.cpp test_session.cpp test_command_assembler.cpp)
target_link_libraries(test_uno_link PRIVATE ddsbot::uno_link GTest::gtest_main)
ddsbot_warnings(test_uno_link)
gtest_discover_tests(test_uno_link)
