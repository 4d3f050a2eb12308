# The Foxglove WebSocket protocol, as bytes and text (no socket): what a
# server sends, what a client asks, one client's session, and the bounded
# queue that keeps a slow client from holding anyone back.
add_library(ddsbot_foxglove STATIC src/protocol.cpp src/session.cpp)
add_library(ddsbot::foxglove ALIAS ddsbot_foxglove)
target_include_directories(ddsbot_foxglove PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_foxglove PUBLIC nlohmann_json::nlohmann_json)
ddsbot_warnings(ddsbot_foxglove)
