#pragma once

#include "ddsbot_core/robot.hpp"
#include "ddsbot_core/side.hpp"

namespace ddsbot::core {

struct BodyTwist {
  double linear_m_s = 0.0;
  double angular_rad_s = 0.0;  // counter-clockwise positive
};

// Differential drive: omega_wheel = (v -/+ omega*b/2)/r, left minus, right plus,
// so that phi' = (v_r - v_l)/b (course §4.1, equation 1).
class DiffDriveKinematics {
 public:
  DiffDriveKinematics(double wheel_radius_m, double wheel_base_m);
  explicit DiffDriveKinematics(const RobotParams& robot)
      : DiffDriveKinematics(robot.wheel_radius_m, robot.wheel_base_m) {}

  double wheel_speed_rad_s(Side side, const BodyTwist& twist) const;
  BodyTwist body_twist(double left_rad_s, double right_rad_s) const;
  double wheel_radius_m() const { return wheel_radius_m_; }
  double wheel_base_m() const { return wheel_base_m_; }

 private:
  double wheel_radius_m_;
  double wheel_base_m_;
};

}  // namespace ddsbot::core
