add_executable(test_foxglove test_foxglove.cpp)
target_link_libraries(test_foxglove PRIVATE ddsbot::foxglove GTest::gtest_main)
ddsbot_warnings(test_foxglove)
gtest_discover_tests(test_foxglove)
# nlohmann's json, inlined into the test's long expressions, trips GCC's
# -Wnull-dereference (a check it cannot follow).
target_compile_options(test_foxglove PRIVATE -Wno-null-dereference)

add_executable(test_scene_messages test_scene_messages.cpp)
target_link_libraries(test_scene_messages PRIVATE ddsbot_bridge_node GTest::gtest_main)
ddsbot_warnings(test_scene_messages)
gtest_discover_tests(test_scene_messages)
target_compile_options(test_scene_messages PRIVATE -Wno-null-dereference)
