add_executable(test_dds test_final_delivery.cpp)
target_link_libraries(test_dds PRIVATE ddsbot::dds ddsbot::msgs GTest::gtest_main)
ddsbot_warnings(test_dds)
gtest_discover_tests(test_dds)
