add_executable(test_core
  test_motor_model.cpp
  test_pwm.cpp
  test_closed_loop.cpp
  test_velocity_controller.cpp
  test_odometry.cpp
  test_kinematics.cpp
  test_wheel_control_loop.cpp
  test_plant.cpp
  test_lockstep_barrier.cpp
  test_schedule.cpp
  test_seq_pairer.cpp
  test_statistics.cpp)
target_link_libraries(test_core PRIVATE ddsbot_core GTest::gtest_main)
ddsbot_warnings(test_core)
gtest_discover_tests(test_core)
