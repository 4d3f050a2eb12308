# The node, its pure parts (rows from samples, sequence tracking) and the
# recording's export are a library, so that the unit tests and the CLI reach them.
add_library(ddsbot_recorder_node STATIC run_recorder.cpp sequence_tracker.cpp recorder_node.cpp
  recording_export.cpp file_sink.cpp)
target_include_directories(ddsbot_recorder_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_recorder_node PUBLIC ddsbot::node ddsbot::recording_files ddsbot::mcap)
# The version a recording names (git describe, at configure time).
find_package(Git QUIET)
set(ddsbot_version "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE ddsbot_version
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(ddsbot_version STREQUAL "")
    set(ddsbot_version "unknown")
  endif()
endif()
target_compile_definitions(ddsbot_recorder_node PRIVATE DDSBOT_VERSION="${ddsbot_version}")
ddsbot_warnings(ddsbot_recorder_node)

add_executable(ddsbot-recorder main.cpp)
target_link_libraries(ddsbot-recorder PRIVATE ddsbot_recorder_node)
ddsbot_warnings(ddsbot-recorder)
