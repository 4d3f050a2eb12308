// The robot constants file (config/robot.yaml). No key has a default: a
// constant that is silently defaulted is a robot that drives wrong. The upper
// bounds are sanity limits for a small differential-drive robot: a value
// beyond them is almost certainly a unit mistake (mm for m, ...).
#include "config/param_builders.hpp"
#include "config/section_builders.hpp"
#include "config/tables.hpp"

namespace ddsbot::config {

using core::MotorParams;
using core::PwmParams;
using core::RobotParams;

const Table<MotorParams>& motor_table() {
  static const Table<MotorParams> table({
      number<&MotorParams::gain_rad_per_v_s>(
          "gain_rad_per_v_s", kRequired, "rad/(V*s)", Range::above(0.0, 1000.0),
          "K, the DC gain of omega(s)/V(s) = K*sigma/(s + sigma), fitted from a step (seed 3.3)"),
      number<&MotorParams::sigma_per_s>("sigma_per_s", kRequired, "1/s", Range::above(0.0, 10000.0),
                                        "sigma, the motor's pole: 1 / time constant"),
  });
  return table;
}

const Table<RobotParams>& robot_table() {
  static const Table<RobotParams> table({
      number<&RobotParams::wheel_radius_m>("wheel_radius_m", kRequired, "m", Range::above(0.0, 1.0),
                                           "half the tyre's outer diameter"),
      number<&RobotParams::wheel_base_m>("wheel_base_m", kRequired, "m", Range::above(0.0, 5.0),
                                         "distance between the two tyres' contact lines"),
      integer<&RobotParams::counts_per_rev>("counts_per_rev", kRequired, "counts/rev", 1, 1000000,
                                            "encoder counts per wheel turn, every edge counted"),
      number<&RobotParams::pwm, &PwmParams::battery_v>("battery_v", kRequired, "V",
                                                       Range::above(0.0, 48.0),
                                                       "battery voltage: full PWM applies it"),
      integer<&RobotParams::pwm, &PwmParams::pwm_max>("pwm_max", kRequired, "duty", 1, 65535,
                                                      "PWM full scale (analogWrite: 255)"),
      number<&RobotParams::sample_period_s>(
          "sample_period_s", kRequired, "s", Range::between(0.0001, 1.0),
          "encoder sample and control period: one wheel state per wheel per period"),
      per_wheel<&RobotParams::motors>("motors", &motor_table),
  });
  return table;
}

}  // namespace ddsbot::config
