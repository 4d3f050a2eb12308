// The robot constants file (config/robot.yaml). No constant has a default: a
// constant that is silently defaulted is a robot that drives wrong. The upper
// bounds are sanity limits for a small differential-drive robot: a value
// beyond them is almost certainly a unit mistake (mm for m, ...).
#include "ddsbot_config/param_builders.hpp"
#include "ddsbot_config/section_builders.hpp"
#include "ddsbot_config/tables.hpp"
#include "ddsbot_protocol.h"

namespace ddsbot::config {

namespace {

// The rates the firmware can be asked for (protocol::kBauds).
std::string check_baud(long long baud) {
  std::string rates;
  for (const std::uint32_t rate : protocol::kBauds) {
    if (baud == static_cast<long long>(rate)) return "";
    rates += (rates.empty() ? "" : ", ") + std::to_string(rate);
  }
  return "must be one of " + rates + " (got " + std::to_string(baud) + ")";
}

std::string check_port(const std::string& port) { return port.empty() ? "must not be empty" : ""; }

}  // namespace

using core::MotorParams;
using core::PwmParams;
using core::RobotParams;

const Table<MotorParams>& motor_table() {
  static const Table<MotorParams> table({
      number<&MotorParams::gain_rad_per_v_s>(
          "gain_rad_per_v_s", kRequired, Unit{"rad/(V*s)"}, Range::above(0.0, 1000.0),
          "K, the DC gain of omega(s)/V(s) = K*sigma/(s + sigma), fitted from a step (ddsbot sysid)"),
      number<&MotorParams::sigma_per_s>("sigma_per_s", kRequired, Unit{"1/s"},
                                        Range::above(0.0, 10000.0),
                                        "sigma, the motor's pole: 1 / time constant"),
  });
  return table;
}

const Table<RobotParams>& robot_table() {
  static const Table<RobotParams> table({
      number<&RobotParams::wheel_radius_m>("wheel_radius_m", kRequired, Unit{"m"},
                                           Range::above(0.0, 1.0),
                                           "half the tyre's outer diameter"),
      number<&RobotParams::wheel_base_m>("wheel_base_m", kRequired, Unit{"m"},
                                         Range::above(0.0, 5.0),
                                         "distance between the two tyres' contact lines"),
      integer<&RobotParams::counts_per_rev>("counts_per_rev", kRequired, Unit{"counts/rev"}, 1,
                                            1000000,
                                            "encoder counts per wheel turn, every edge counted"),
      number<&RobotParams::pwm, &PwmParams::battery_v>("battery_v", kRequired, Unit{"V"},
                                                       Range::above(0.0, 48.0),
                                                       "battery voltage: full PWM applies it"),
      integer<&RobotParams::pwm, &PwmParams::pwm_max>("pwm_max", kRequired, Unit{"duty"}, 1, 65535,
                                                      "PWM full scale (analogWrite: 255)"),
      number<&RobotParams::sample_period_s>(
          "sample_period_s", kRequired, Unit{"s"}, Range::between(0.0001, 1.0),
          "encoder sample and control period: one wheel state per wheel per period"),
      per_wheel<&RobotParams::motors>("motors", &motor_table),
  });
  return table;
}

// No defaults but the rate's: which way a wheel turns is the robot's wiring,
// and a silently defaulted direction is a robot that turns on the spot.
const Table<RobotHardware>& robot_hardware_table() {
  static const Table<RobotHardware> table({
      text<&RobotHardware::port>("port", kRequired, TypeName{"path"},
                                 "the Uno's serial port: ls /dev/ttyACM* before and after "
                                 "plugging it in (the gateway's --port overrides it)",
                                 &check_port),
      integer<&RobotHardware::baud>("baud", protocol::kBootBaud, Unit{"baud"}, protocol::kBauds[0],
                                    protocol::kBauds[protocol::kBaudCount - 1],
                                    "serial rate; the firmware boots at the default and "
                                    "switches once set up",
                                    &check_baud),
      flag<&RobotHardware::invert_left_encoder>("invert_left_encoder", kRequired,
                                                "the left encoder counts down going forward"),
      flag<&RobotHardware::invert_right_encoder>("invert_right_encoder", kRequired,
                                                 "the right encoder counts down going forward"),
      flag<&RobotHardware::invert_left_motor>("invert_left_motor", kRequired,
                                              "the left motor turns backwards on + volts"),
      flag<&RobotHardware::invert_right_motor>("invert_right_motor", kRequired,
                                               "the right motor turns backwards on + volts"),
  });
  return table;
}

const Table<RobotFile>& robot_file_table() {
  static const Table<RobotFile> table([] {
    std::vector<Param<RobotFile>> params = lifted<&RobotFile::constants>(robot_table());
    params.push_back(optional_section<&RobotFile::hardware>("hardware", &robot_hardware_table,
                                                            "the block: needed in hardware mode"));
    params.push_back(text<&RobotFile::name>(
        "name", std::string("ddsbot"), TypeName{"ROS 2 name"},
        "the robot's name among others on one network: its ROS 2 namespace and frame prefix "
        "(ros2.namespace, ros2.frame_prefix)",
        &check_ros2_name));
    return params;
  }());
  return table;
}

}  // namespace ddsbot::config
