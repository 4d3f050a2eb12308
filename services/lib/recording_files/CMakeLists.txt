# Recorded runs as files: TSV for any tool, MAT v5 for MATLAB (the course's
# stepData.mat layout among them). Pure apart from file IO: no DDS, no YAML.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)

add_library(ddsbot_recording_files STATIC
  src/recording.cpp
  src/tsv.cpp
  src/mat.cpp
  src/recording_folder.cpp)
add_library(ddsbot::recording_files ALIAS ddsbot_recording_files)
target_include_directories(ddsbot_recording_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_recording_files PUBLIC ddsbot::core PRIVATE PkgConfig::MATIO)
ddsbot_warnings(ddsbot_recording_files)
