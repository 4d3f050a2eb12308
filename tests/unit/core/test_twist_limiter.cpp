// The body-twist limiter against its closed forms: a step becomes a ramp of
// the bound's slope and duration, deceleration has its own bound, speeds are
// clamped, and with a jerk bound the step becomes an S-curve whose duration
// is V/A + A/J (or 2*sqrt(V/J) when the acceleration never reaches A).
#include <gtest/gtest.h>

#include <cmath>

#include "ddsbot_core/twist_limiter.hpp"
#include "ddsbot_core/wheel_control_loop.hpp"

namespace ddsbot::core {
namespace {

constexpr double kDt = 0.01;

AxisLimits accel_only(double a, double d) {
  AxisLimits l;
  l.max_acceleration = a;
  l.max_deceleration = d;
  return l;
}

// Ticks until the limiter's speed equals the target.
int ticks_to_reach(AxisLimiter& limiter, double target, double dt, int max_ticks = 100000) {
  for (int k = 1; k <= max_ticks; ++k) {
    if (limiter.step(target, dt) == target) return k;
  }
  return -1;
}

TEST(TwistLimiter, AStepBecomesARampOfTheAccelerationsSlope) {
  // 0 -> 0.5 m/s at 1 m/s^2 in 10 ms ticks: v_k = 0.01*k m/s, there at k = 50.
  AxisLimiter limiter(accel_only(1.0, 0.0));
  for (int k = 1; k <= 49; ++k) EXPECT_NEAR(limiter.step(0.5, kDt), 0.01 * k, 1e-12) << k;
  EXPECT_EQ(limiter.step(0.5, kDt), 0.5);
  EXPECT_EQ(limiter.step(0.5, kDt), 0.5);  // and stays
}

TEST(TwistLimiter, SlowingDownHasItsOwnBound) {
  // Up at 1 m/s^2 (50 ticks), down to 0 at 2.5 m/s^2: 0.5/2.5 = 0.2 s = 20 ticks.
  AxisLimiter limiter(accel_only(1.0, 2.5));
  EXPECT_EQ(ticks_to_reach(limiter, 0.5, kDt), 50);
  for (int k = 1; k <= 19; ++k) EXPECT_NEAR(limiter.step(0.0, kDt), 0.5 - 0.025 * k, 1e-12) << k;
  EXPECT_EQ(limiter.step(0.0, kDt), 0.0);
  // Backwards is speeding up again: -0.3 m/s at 1 m/s^2 takes 30 ticks.
  EXPECT_EQ(ticks_to_reach(limiter, -0.3, kDt), 30);
}

TEST(TwistLimiter, SpeedsAreClampedForwardAndBackward) {
  AxisLimits l;
  l.max_speed = 0.4;
  l.max_reverse_speed = 0.1;
  AxisLimiter limiter(l);
  EXPECT_EQ(limiter.step(2.0, kDt), 0.4);
  EXPECT_EQ(limiter.step(-2.0, kDt), -0.1);
  EXPECT_EQ(limiter.step(0.25, kDt), 0.25);
}

TEST(TwistLimiter, AJerkBoundGivesAnSCurveOfDurationVOverAPlusAOverJ) {
  // V = 0.5 m/s, A = 1 m/s^2, J = 10 m/s^3, 1 ms ticks: the acceleration
  // rises for A/J = 0.1 s, holds, falls for 0.1 s; in all V/A + A/J = 0.6 s.
  AxisLimits l = accel_only(1.0, 1.0);
  l.max_jerk = 10.0;
  AxisLimiter limiter(l);
  const double dt = 0.001;
  double previous_a = 0, peak_a = 0, previous_v = 0;
  int k = 0;
  for (; k < 2000 && limiter.speed() < 0.5; ++k) {
    const double v = limiter.step(0.5, dt);
    EXPECT_GE(v, previous_v);  // monotonic: no overshoot, no dip
    EXPECT_LE(v, 0.5);
    // While the jerk bound holds (all but the last step onto the target).
    if (v < 0.5) {
      EXPECT_LE(std::fabs(limiter.acceleration() - previous_a), 10.0 * dt + 1e-9) << k;
    }
    peak_a = std::max(peak_a, limiter.acceleration());
    previous_a = limiter.acceleration();
    previous_v = v;
    // Half-way up the first ramp, t = 0.05 s: v = J t^2 / 2 = 0.0125 m/s.
    if (k + 1 == 50) {
      EXPECT_NEAR(v, 10.0 * 0.05 * 0.05 / 2, 1e-3);
    }
  }
  EXPECT_NEAR(k * dt, 0.6, 0.003);
  EXPECT_NEAR(peak_a, 1.0, 1e-9);
}

TEST(TwistLimiter, JerkAloneGivesATriangleOfAccelerationOfDurationTwoRootVOverJ) {
  // Without an acceleration bound the acceleration rises at J and falls at
  // J, peaking at sqrt(V*J) half-way: T = 2*sqrt(V/J) = 2*sqrt(0.05) = 0.447 s.
  AxisLimits l;
  l.max_jerk = 10.0;
  AxisLimiter limiter(l);
  const int k = ticks_to_reach(limiter, 0.5, 0.001);
  EXPECT_NEAR(k * 0.001, 2 * std::sqrt(0.05), 0.003);
}

TEST(TwistLimiter, NoBoundsLeaveTheCommandAlone) {
  TwistLimiter limiter{TwistLimits{}};
  EXPECT_FALSE(limiter.active());
  const BodyTwist out = limiter.step(BodyTwist{3.0, -2.0}, kDt);
  EXPECT_EQ(out.linear_m_s, 3.0);
  EXPECT_EQ(out.angular_rad_s, -2.0);
}

TEST(TwistLimiter, BothWheelsLoopsRampTheBodysCommandAlike) {
  // A body step of 0.2 m/s with 0.5 m/s^2: each wheel's reference ramps at
  // 0.5/r rad/s^2, r the wheel radius; 0.2/0.5 = 0.4 s = 40 ticks of 10 ms.
  RobotParams robot;
  robot.wheel_radius_m = 0.05;
  robot.wheel_base_m = 0.2;
  ControllerSettings settings;
  settings.kp_v_s_per_rad = 1.0;
  settings.setpoint_timeout_s = 1.0;
  settings.limits.linear = accel_only(0.5, 0.5);
  const DiffDriveKinematics kinematics(robot);
  std::vector<double> refs[2];
  for (Side side : kSides) {
    WheelControlLoop loop(wheel_loop_params(robot, settings, side, false), kinematics,
                          make_velocity_estimator(VelocityEstimatorKind::difference, 3200));
    loop.on_body_command(0, BodyTwist{0.2, 0.0});
    for (std::uint64_t k = 0; k <= 45; ++k) {
      WheelStateSample state;
      state.seq = k;
      state.stamp_ns = static_cast<std::int64_t>(k) * 10'000'000;
      loop.on_state(state);
      const auto command = loop.next_command();
      ASSERT_TRUE(command);
      refs[static_cast<int>(side)].push_back(command->reference_rad_s);
    }
  }
  for (std::size_t k = 1; k < refs[0].size(); ++k) {
    const double body_m_s = std::min(0.2, 0.5 * 0.01 * static_cast<double>(k));
    EXPECT_NEAR(refs[0][k], body_m_s / 0.05, 1e-9) << k;
    EXPECT_EQ(refs[0][k], refs[1][k]) << k;  // straight ahead: the same speed, same bits
  }
}

}  // namespace
}  // namespace ddsbot::core
