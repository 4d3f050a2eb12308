# The YAML configuration every ddsbot process loads: the declaration tables,
# the validator built on them, and the reference they document.
find_package(yaml-cpp REQUIRED)

add_library(ddsbot_config STATIC
  src/closest_key.cpp
  src/config_enums.cpp
  src/config_loader.cpp
  src/graph_tables.cpp
  src/live_tunable.cpp
  src/hardware_tables.cpp
  src/list_tables.cpp
  src/param_reference.cpp
  src/robot_tables.cpp
  src/yaml_reader.cpp
  src/effective_config.cpp
)
add_library(ddsbot::config ALIAS ddsbot_config)
target_include_directories(ddsbot_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(ddsbot_config PUBLIC cxx_std_17)
# The serial protocol's frame sizes, for the link budget check.
target_link_libraries(ddsbot_config PUBLIC ddsbot::core yaml-cpp PRIVATE ddsbot::uno_protocol)
ddsbot_warnings(ddsbot_config)
