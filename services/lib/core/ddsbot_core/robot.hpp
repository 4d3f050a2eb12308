// The physical robot's constants (config/robot.yaml), shared by every
// service. The config's declaration table is the one place their keys, units,
// ranges and documentation are written; none of them has a default, because a
// robot constant silently defaulted is a robot that drives wrong.
#pragma once

#include <cstdint>

#include "ddsbot_core/motor_model.hpp"
#include "ddsbot_core/pwm.hpp"
#include "ddsbot_core/side.hpp"
#include "ddsbot_core/stamp.hpp"

namespace ddsbot::core {

struct RobotParams {
  double wheel_radius_m{};
  double wheel_base_m{};  // between the two tyres' contact lines
  int counts_per_rev{};   // encoder counts per wheel turn
  PwmParams pwm;          // battery voltage and PWM full scale
  double sample_period_s{};
  PerWheel<MotorParams> motors;

  std::int64_t sample_period_ns() const { return to_ns(sample_period_s); }
};

}  // namespace ddsbot::core
