# The firmware's Arduino-free logic, compiled for the host from the very
# headers the sketch uses (firmware/ddsbot_uno/src).
add_executable(test_firmware test_protocol.cpp test_quadrature.cpp test_firmware_logic.cpp)
target_include_directories(test_firmware PRIVATE ${PROJECT_SOURCE_DIR}/firmware/ddsbot_uno/src)
target_link_libraries(test_firmware PRIVATE GTest::gtest_main)
ddsbot_warnings(test_firmware)
gtest_discover_tests(test_firmware)
