#include "ddsbot_core/kinematics.hpp"

namespace ddsbot::core {

DiffDriveKinematics::DiffDriveKinematics(double wheel_radius_m, double wheel_base_m)
    : wheel_radius_m_(wheel_radius_m), wheel_base_m_(wheel_base_m) {}

double DiffDriveKinematics::wheel_speed_rad_s(Side side, const BodyTwist& twist) const {
  const double half_track_m_s = 0.5 * twist.angular_rad_s * wheel_base_m_;
  const double ground_m_s =
      side == Side::left ? twist.linear_m_s - half_track_m_s : twist.linear_m_s + half_track_m_s;
  return ground_m_s / wheel_radius_m_;
}

BodyTwist DiffDriveKinematics::body_twist(double left_rad_s, double right_rad_s) const {
  const double left_m_s = left_rad_s * wheel_radius_m_;
  const double right_m_s = right_rad_s * wheel_radius_m_;
  return BodyTwist{0.5 * (left_m_s + right_m_s), (right_m_s - left_m_s) / wheel_base_m_};
}

}  // namespace ddsbot::core
