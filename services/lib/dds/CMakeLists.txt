# The one thin DDS layer: participant, typed writer and reader, QoS chosen in
# one place, and waiting through WaitSets with a stop guard.
add_library(ddsbot_dds STATIC
  src/participant.cpp
  src/qos.cpp
  src/waiter.cpp
  src/shutdown_signal.cpp
  src/writer_watch.cpp
  src/network.cpp
  src/discovery_server.cpp
  src/security_check.cpp
  src/process_exit.cpp)
add_library(ddsbot::dds ALIAS ddsbot_dds)
target_include_directories(ddsbot_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_dds PUBLIC ddsbot::core fastrtps fastcdr Threads::Threads
  PRIVATE OpenSSL::Crypto)
ddsbot_warnings(ddsbot_dds)
