# The YAML configuration loader every ddsbot service links against.
find_package(yaml-cpp REQUIRED)

add_library(ddsbot_config STATIC
  closest_key.cpp
  config_enums.cpp
  config_loader.cpp
  list_readers.cpp
  section_readers.cpp
  yaml_reader.cpp
)
# Users include "config/config_loader.hpp", so the include root is services/.
target_include_directories(ddsbot_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(ddsbot_config PUBLIC cxx_std_17)
target_link_libraries(ddsbot_config PUBLIC yaml-cpp)
if(COMMAND ddsbot_warnings)
  ddsbot_warnings(ddsbot_config)
endif()
