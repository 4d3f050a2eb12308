# System identification and controller design: pure (Eigen, the core and the
# recording's columns), so the CLI, tests and benchmarks share one engine.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(ddsbot_identification STATIC
  src/series.cpp
  src/open_loop.cpp
  src/step_guess.cpp
  src/position_fit.cpp
  src/identify.cpp
  src/design.cpp
  src/predict.cpp
  src/step_metrics.cpp
  src/identified_yaml.cpp)
add_library(ddsbot::identification ALIAS ddsbot_identification)
target_include_directories(ddsbot_identification PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_identification PUBLIC ddsbot::core ddsbot::recording_files
  PRIVATE Eigen3::Eigen)
ddsbot_warnings(ddsbot_identification)
