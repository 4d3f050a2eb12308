# Recorded runs as files: TSV for any tool, MAT v5 for MATLAB (the course's
# stepData.mat layout among them). Pure apart from file IO: no DDS, no YAML.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED matio)

# matio is opened on first use (src/matio_library.hpp says why): its header
# at build time, and the SONAME of the library the header came with.
find_library(DDSBOT_MATIO_LIBRARY NAMES matio HINTS ${MATIO_LIBRARY_DIRS} REQUIRED)
find_program(DDSBOT_OBJDUMP NAMES objdump REQUIRED)
file(REAL_PATH "${DDSBOT_MATIO_LIBRARY}" matio_file)
execute_process(COMMAND "${DDSBOT_OBJDUMP}" -p "${matio_file}" OUTPUT_VARIABLE matio_headers
                COMMAND_ERROR_IS_FATAL ANY)
string(REGEX MATCH "SONAME[ \t]+([^ \t\r\n]+)" matio_soname_line "${matio_headers}")
if(NOT CMAKE_MATCH_1)
  message(FATAL_ERROR "no SONAME in ${matio_file}")
endif()
set(DDSBOT_MATIO_SONAME "${CMAKE_MATCH_1}")

add_library(ddsbot_recording_files STATIC
  src/recording.cpp
  src/tsv.cpp
  src/mat.cpp
  src/matio_library.cpp
  src/recording_folder.cpp)
add_library(ddsbot::recording_files ALIAS ddsbot_recording_files)
target_include_directories(ddsbot_recording_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(ddsbot_recording_files SYSTEM PRIVATE ${MATIO_INCLUDE_DIRS})
target_compile_definitions(ddsbot_recording_files PRIVATE
  DDSBOT_MATIO_SONAME="${DDSBOT_MATIO_SONAME}")
target_link_libraries(ddsbot_recording_files PUBLIC ddsbot::core PRIVATE ${CMAKE_DL_LIBS})
ddsbot_warnings(ddsbot_recording_files)
