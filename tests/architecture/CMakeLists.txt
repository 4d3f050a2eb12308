# The architecture, checked on the sources (no library linked).
add_executable(test_architecture test_layers.cpp test_declared_once.cpp)
target_link_libraries(test_architecture PRIVATE GTest::gtest_main)
target_compile_definitions(test_architecture PRIVATE DDSBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ddsbot_warnings(test_architecture)
gtest_discover_tests(test_architecture)
