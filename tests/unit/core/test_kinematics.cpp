// Differential-drive kinematics: omega_wheel = (v -/+ omega*b/2)/r.
#include <gtest/gtest.h>

#include "ddsbot_core/kinematics.hpp"

namespace {

using ddsbot::core::BodyTwist;
using ddsbot::core::DiffDriveKinematics;
using ddsbot::core::Side;

const DiffDriveKinematics kKin(0.035, 0.20);

TEST(Kinematics, ArcWheelSpeeds) {
  // v = 0.03 m/s, omega = 0.3 rad/s, omega*b/2 = 0.03 m/s:
  // left (0.03 - 0.03)/0.035 = 0, right (0.03 + 0.03)/0.035 = 1.7142857143 rad/s.
  const BodyTwist twist{0.03, 0.3};
  EXPECT_NEAR(kKin.wheel_speed_rad_s(Side::left, twist), 0.0, 1e-15);
  EXPECT_NEAR(kKin.wheel_speed_rad_s(Side::right, twist), 1.7142857143, 1e-10);
}

TEST(Kinematics, StraightWheelSpeeds) {
  // 0.03/0.035 = 0.8571428571 rad/s on both wheels.
  const BodyTwist twist{0.03, 0.0};
  EXPECT_NEAR(kKin.wheel_speed_rad_s(Side::left, twist), 0.8571428571, 1e-10);
  EXPECT_NEAR(kKin.wheel_speed_rad_s(Side::right, twist), 0.8571428571, 1e-10);
}

TEST(Kinematics, SpinWheelSpeedsAreOppositeLeftBackwards) {
  // omega = 0.5: +/- 0.5*0.1/0.035 = +/- 1.4285714286 rad/s, left negative (CCW).
  const BodyTwist twist{0.0, 0.5};
  EXPECT_NEAR(kKin.wheel_speed_rad_s(Side::left, twist), -1.4285714286, 1e-10);
  EXPECT_NEAR(kKin.wheel_speed_rad_s(Side::right, twist), 1.4285714286, 1e-10);
}

TEST(Kinematics, BodyTwistFromWheelSpeeds) {
  // left 0, right 1.7142857 rad/s -> v_r = 0.06 m/s: v = 0.03 m/s, omega = 0.06/0.2 = 0.3 rad/s.
  const BodyTwist twist = kKin.body_twist(0.0, 0.06 / 0.035);
  EXPECT_NEAR(twist.linear_m_s, 0.03, 1e-15);
  EXPECT_NEAR(twist.angular_rad_s, 0.3, 1e-14);
  // left 2, right -2 rad/s: v = 0, omega = (-0.07 - 0.07)/0.2 = -0.7 rad/s (clockwise).
  const BodyTwist cw = kKin.body_twist(2.0, -2.0);
  EXPECT_NEAR(cw.linear_m_s, 0.0, 1e-15);
  EXPECT_NEAR(cw.angular_rad_s, -0.7, 1e-14);
}

TEST(Kinematics, RoundTripThroughWheelSpeeds) {
  // v = -0.1, omega = 1.3: left (-0.1 - 0.13)/0.035 = -6.5714286, right 0.03/0.035 = 0.8571429;
  // back: v = 0.035*(-6.5714286 + 0.8571429)/2 = -0.1, omega = 0.035*(7.4285714)/0.2 = 1.3.
  const BodyTwist twist{-0.1, 1.3};
  const double left = kKin.wheel_speed_rad_s(Side::left, twist);
  const double right = kKin.wheel_speed_rad_s(Side::right, twist);
  EXPECT_NEAR(left, -0.23 / 0.035, 1e-12);
  EXPECT_NEAR(right, 0.03 / 0.035, 1e-12);
  const BodyTwist back = kKin.body_twist(left, right);
  EXPECT_NEAR(back.linear_m_s, -0.1, 1e-14);
  EXPECT_NEAR(back.angular_rad_s, 1.3, 1e-14);
}

}  // namespace
