# The pure part (rows from samples) is a library so the unit tests link it.
add_library(ddsbot_recorder_core STATIC run_recorder.cpp sequence_tracker.cpp)
target_include_directories(ddsbot_recorder_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_recorder_core PUBLIC ddsbot::core ddsbot::recording_files)
ddsbot_warnings(ddsbot_recorder_core)

add_executable(ddsbot-recorder main.cpp recorder_node.cpp)
target_link_libraries(ddsbot-recorder PRIVATE ddsbot::node ddsbot_recorder_core)
ddsbot_warnings(ddsbot-recorder)
