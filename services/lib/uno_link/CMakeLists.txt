# The host's side of the Uno link, pure: the session (what to send, which
# frames to believe, when the link is down), the mapping of the firmware's
# sample numbers and times to the run's, and the assembly of both wheels'
# commands. The gateway and the simulated Uno share it.
add_library(ddsbot_uno_link STATIC src/session.cpp src/stamp_mapper.cpp src/command_assembler.cpp)
add_library(ddsbot::uno_link ALIAS ddsbot_uno_link)
target_include_directories(ddsbot_uno_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_uno_link PUBLIC ddsbot::core ddsbot::uno_protocol)
ddsbot_warnings(ddsbot_uno_link)
