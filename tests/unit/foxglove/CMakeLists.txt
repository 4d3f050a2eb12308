add_executable(test_foxglove test_foxglove.cpp)
target_link_libraries(test_foxglove PRIVATE ddsbot::foxglove GTest::gtest_main)
ddsbot_warnings(test_foxglove)
gtest_discover_tests(test_foxglove)
# nlohmann's json, inlined into the test's long expressions, trips GCC's
# -Wnull-dereference (a check it cannot follow).
target_compile_options(test_foxglove PRIVATE -Wno-null-dereference)
