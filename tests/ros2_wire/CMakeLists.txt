# ddsbot-ros2-probe: an independent outside ROS 2 client that checks what
# ddsbot-ros2 puts on the wire. Its types are generated at build time from
# ros2_interfaces.idl (written from the ROS 2 .msg files, not from the
# product's idl/ros2/), into the build tree; nothing generated is committed.
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(probe_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(probe_gen_tmp ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen-tmp)
file(MAKE_DIRECTORY ${probe_gen_dir} ${probe_gen_tmp})
set(probe_idl ${CMAKE_CURRENT_SOURCE_DIR}/ros2_interfaces.idl)
set(probe_gen_sources
  ${probe_gen_dir}/ros2_interfaces.cxx ${probe_gen_dir}/ros2_interfacesPubSubTypes.cxx
  ${probe_gen_dir}/ros2_interfaces.h ${probe_gen_dir}/ros2_interfacesPubSubTypes.h)
add_custom_command(
  OUTPUT ${probe_gen_sources}
  COMMAND ${FASTDDSGEN} -replace -t ${probe_gen_tmp} -d ${probe_gen_dir} ${probe_idl}
  DEPENDS ${probe_idl}
  COMMENT "fastddsgen: generating the probe's ROS 2 types from tests/ros2_wire/ros2_interfaces.idl"
  VERBATIM)

# Generated code is built without our warning flags (we do not control what
# fastddsgen writes) and its headers are SYSTEM, so they do not warn in ours.
add_library(ddsbot_ros2_probe_types STATIC ${probe_gen_sources})
target_include_directories(ddsbot_ros2_probe_types SYSTEM PUBLIC ${probe_gen_dir})
target_link_libraries(ddsbot_ros2_probe_types PUBLIC fastrtps fastcdr)

add_executable(ddsbot-ros2-probe
  probe.cpp
  probe_options.cpp
  probe_session.cpp
  line_file.cpp
  wire_participant.cpp
  discovery_log.cpp
  raw_payload_type.cpp
  captures.cpp
  ros2_rows.cpp
  reader_thread.cpp
  cmd_vel_publisher.cpp)
target_link_libraries(ddsbot-ros2-probe PRIVATE ddsbot_ros2_probe_types fastrtps fastcdr Threads::Threads)
if(COMMAND ddsbot_warnings)
  ddsbot_warnings(ddsbot-ros2-probe)
endif()
