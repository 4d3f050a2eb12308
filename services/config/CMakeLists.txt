# The YAML configuration every ddsbot process loads: the declaration tables,
# the validator built on them, and the reference they document.
find_package(yaml-cpp REQUIRED)

add_library(ddsbot_config STATIC
  closest_key.cpp
  config_enums.cpp
  config_loader.cpp
  graph_tables.cpp
  hardware_tables.cpp
  list_tables.cpp
  param_reference.cpp
  robot_tables.cpp
  yaml_reader.cpp
)
# Users include "config/config_loader.hpp", so the include root is services/.
target_include_directories(ddsbot_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(ddsbot_config PUBLIC cxx_std_17)
target_link_libraries(ddsbot_config PUBLIC ddsbot_core yaml-cpp)
# The serial protocol's frame sizes, for the link budget check.
target_include_directories(ddsbot_config PRIVATE ${PROJECT_SOURCE_DIR}/firmware/ddsbot_uno/src)
ddsbot_warnings(ddsbot_config)
