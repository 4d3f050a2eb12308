# Generates C++ types from idl/*.idl with Debian's fastddsgen at build time, into
# the build tree. Nothing generated is committed.
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(DDSBOT_IDL_FILES Header Wheel Body Status Link Monitor Recorder Parameter Scenario)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/msg)
file(MAKE_DIRECTORY ${gen_dir})

set(idl_paths)
set(gen_sources)
foreach(name IN LISTS DDSBOT_IDL_FILES)
  list(APPEND idl_paths ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
  list(APPEND gen_sources
    ${gen_dir}/${name}.cxx ${gen_dir}/${name}PubSubTypes.cxx
    ${gen_dir}/${name}.h ${gen_dir}/${name}PubSubTypes.h)
endforeach()

# Its preprocessed copies go to the build tree, not /tmp.
set(gen_tmp ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen-tmp)
file(MAKE_DIRECTORY ${gen_tmp})
add_custom_command(
  OUTPUT ${gen_sources}
  COMMAND ${FASTDDSGEN} -replace -t ${gen_tmp} -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${gen_dir} ${idl_paths}
  DEPENDS ${idl_paths}
  COMMENT "fastddsgen: generating DDS types from idl/*.idl"
  VERBATIM)

# Each type's IDL text, for recordings to carry as their schema.
add_executable(ddsbot_schema_text schema_text.cpp)
set(schemas_header ${gen_dir}/schemas.hpp)
set(idl_names)
foreach(name IN LISTS DDSBOT_IDL_FILES)
  list(APPEND idl_names ${name}.idl)
endforeach()
add_custom_command(
  OUTPUT ${schemas_header}
  COMMAND ddsbot_schema_text ${schemas_header} ${CMAKE_CURRENT_SOURCE_DIR} ${idl_names}
  DEPENDS ${idl_paths} ddsbot_schema_text
  COMMENT "idl: the schema text of each type"
  VERBATIM)

add_library(ddsbot_msgs STATIC ${gen_sources} ${schemas_header})
add_library(ddsbot::msgs ALIAS ddsbot_msgs)
# Consumers write #include "msg/Wheel.h".
target_include_directories(ddsbot_msgs SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ddsbot_msgs PUBLIC fastrtps fastcdr)
set_target_properties(ddsbot_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)

# ROS 2's messages as their DDS types (idl/ros2/), for ddsbot-ros2 and its
# tests: a library of their own, since nothing else of the graph needs them.
set(DDSBOT_ROS2_IDL_FILES builtin_interfaces std_msgs geometry_msgs nav_msgs tf2_msgs
  sensor_msgs diagnostic_msgs rmw_dds_common)
set(ros2_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/ros2)
file(MAKE_DIRECTORY ${ros2_gen_dir})
set(ros2_idl_paths)
set(ros2_gen_sources)
foreach(name IN LISTS DDSBOT_ROS2_IDL_FILES)
  list(APPEND ros2_idl_paths ${CMAKE_CURRENT_SOURCE_DIR}/ros2/${name}.idl)
  list(APPEND ros2_gen_sources
    ${ros2_gen_dir}/${name}.cxx ${ros2_gen_dir}/${name}PubSubTypes.cxx
    ${ros2_gen_dir}/${name}.h ${ros2_gen_dir}/${name}PubSubTypes.h)
endforeach()
add_custom_command(
  OUTPUT ${ros2_gen_sources}
  COMMAND ${FASTDDSGEN} -replace -t ${gen_tmp} -I ${CMAKE_CURRENT_SOURCE_DIR}/ros2 -d ${ros2_gen_dir} ${ros2_idl_paths}
  DEPENDS ${ros2_idl_paths}
  COMMENT "fastddsgen: generating ROS 2's DDS types from idl/ros2/*.idl"
  VERBATIM)
add_library(ddsbot_ros2_msgs STATIC ${ros2_gen_sources})
add_library(ddsbot::ros2_msgs ALIAS ddsbot_ros2_msgs)
# Consumers write #include "ros2/nav_msgs.h"; the generated headers include
# each other by their bare names.
target_include_directories(ddsbot_ros2_msgs SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated
  ${ros2_gen_dir})
target_link_libraries(ddsbot_ros2_msgs PUBLIC fastrtps fastcdr)
set_target_properties(ddsbot_ros2_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)
