find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
add_executable(test_recording_files test_tsv.cpp test_mat.cpp)
# matio directly too: the tests write files as MATLAB would, not as we do.
target_link_libraries(test_recording_files PRIVATE ddsbot::recording_files PkgConfig::MATIO
  GTest::gtest_main)
ddsbot_warnings(test_recording_files)
gtest_discover_tests(test_recording_files)
