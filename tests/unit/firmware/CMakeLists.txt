# The firmware's Arduino-free logic, compiled for the host from the very
# headers the sketch uses (firmware/ddsbot_uno/src, through ddsbot::uno_protocol).
add_executable(test_firmware test_protocol.cpp test_quadrature.cpp test_firmware_logic.cpp)
target_link_libraries(test_firmware PRIVATE ddsbot::uno_protocol GTest::gtest_main)
ddsbot_warnings(test_firmware)
gtest_discover_tests(test_firmware)
