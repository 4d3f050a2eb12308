add_library(ddsbot_replay_node STATIC replay_node.cpp)
target_include_directories(ddsbot_replay_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_replay_node PUBLIC ddsbot::node ddsbot::mcap)
ddsbot_warnings(ddsbot_replay_node)

add_executable(ddsbot-replay main.cpp)
target_link_libraries(ddsbot-replay PRIVATE ddsbot_replay_node)
ddsbot_warnings(ddsbot-replay)
