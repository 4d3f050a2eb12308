# The node and its pure parts (rows from samples, sequence tracking) are a
# library, so that the unit tests reach both.
add_library(ddsbot_recorder_node STATIC run_recorder.cpp sequence_tracker.cpp recorder_node.cpp)
target_include_directories(ddsbot_recorder_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_recorder_node PUBLIC ddsbot::node ddsbot::recording_files)
ddsbot_warnings(ddsbot_recorder_node)

add_executable(ddsbot-recorder main.cpp)
target_link_libraries(ddsbot-recorder PRIVATE ddsbot_recorder_node)
ddsbot_warnings(ddsbot-recorder)
