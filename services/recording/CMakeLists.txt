# Recorded runs as files: TSV for any tool, MAT v5 for MATLAB (the seed's
# stepData.mat layout among them). Pure apart from file IO: no DDS, no YAML.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)

add_library(ddsbot_recording STATIC
  src/recording.cpp
  src/tsv.cpp
  src/mat.cpp
  src/recording_folder.cpp)
target_include_directories(ddsbot_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_recording PUBLIC ddsbot_core PRIVATE PkgConfig::MATIO)
ddsbot_warnings(ddsbot_recording)
