// The robot of config/robot.yaml (the course's motor: K = 2.2 rad/(V*s),
// sigma = 5 1/s; 3200 counts a turn; 7.8 V through 8-bit PWM; 10 ms), for
// tests and benchmarks that need a whole robot.
#pragma once

#include "ddsbot_core/robot.hpp"

namespace ddsbot::testing {

inline core::RobotParams seed_robot() {
  core::RobotParams robot;
  robot.wheel_radius_m = 0.035;
  robot.wheel_base_m = 0.20;
  robot.counts_per_rev = 3200;
  robot.pwm = {7.8, 255};
  robot.sample_period_s = 0.01;
  for (core::Side side : core::kSides) robot.motors[side] = {2.2, 5.0};
  return robot;
}

}  // namespace ddsbot::testing
