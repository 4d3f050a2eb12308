# The pure core: models, control, estimation and kinematics. It includes no DDS,
# YAML or OS headers; time enters as dt or as stamps.
add_library(ddsbot_core STATIC
  src/motor_model.cpp
  src/pwm.cpp
  src/pose_integration.cpp
  src/twist_limiter.cpp
  src/odometry.cpp
  src/odometry_covariance.cpp
  src/kinematics.cpp
  src/velocity_estimator.cpp
  src/velocity_controller.cpp
  src/reference_tracker.cpp
  src/wheel_control_loop.cpp
  src/diff_drive_plant.cpp
  src/lockstep_barrier.cpp
  src/schedule.cpp
  src/latency_histogram.cpp
  src/cyclic_clock.cpp
  src/address.cpp)
add_library(ddsbot::core ALIAS ddsbot_core)
target_include_directories(ddsbot_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
ddsbot_warnings(ddsbot_core)
