// The robot constants file the config tests build on: config/robot.yaml's
// values, with every key (all are required).
#pragma once

namespace ddsbot::testing {

inline constexpr const char* kRobotYaml = R"(wheel_radius_m: 0.035
wheel_base_m: 0.20
counts_per_rev: 3200
battery_v: 7.8
pwm_max: 255
sample_period_s: 0.01
motors:
  left: { gain_rad_per_v_s: 2.2, sigma_per_s: 5.0 }
  right: { gain_rad_per_v_s: 2.2, sigma_per_s: 5.0 }
)";

// A hardware block for the robot file above (config/robot.yaml's).
inline constexpr const char* kRobotHardwareYaml = R"(hardware:
  port: /dev/ttyACM0
  baud: 115200
  invert_left_encoder: false
  invert_right_encoder: true
  invert_left_motor: false
  invert_right_motor: true
)";

}  // namespace ddsbot::testing
