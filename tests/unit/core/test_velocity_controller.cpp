// The wheel velocity control law: u = u_ff + Kp*e (+ integral), saturated at
// +/- the battery voltage, with conditional integration against windup.
#include <gtest/gtest.h>

#include <cmath>

#include "ddsbot_core/velocity_controller.hpp"

namespace {

using ddsbot::core::VelocityController;
using ddsbot::core::VelocityControllerParams;

constexpr double kDt = 0.01;

VelocityControllerParams p_only() {
  VelocityControllerParams p;
  p.kp_v_s_per_rad = 2.0;
  p.ki_v_per_rad = 0.0;
  p.feedforward_v_s_per_rad = 0.0;
  p.limit_v = 7.8;
  return p;
}

TEST(VelocityController, ProportionalLaw) {
  VelocityController c(p_only());
  // e = 1 - 0.25 = 0.75 -> u = 2*0.75 = 1.5 V.
  EXPECT_NEAR(c.update(1.0, 0.25, kDt), 1.5, 1e-15);
  // e = 0.5 - 1.5 = -1 -> u = -2 V.
  EXPECT_NEAR(c.update(0.5, 1.5, kDt), -2.0, 1e-15);
  // No error, no voltage (pure P).
  EXPECT_EQ(c.update(3.0, 3.0, kDt), 0.0);
  EXPECT_EQ(c.integral_v(), 0.0);
}

TEST(VelocityController, SaturatesAtTheLimit) {
  VelocityController c(p_only());
  // e = 10 -> 20 V, clamped to 7.8 V; e = -10 -> -7.8 V.
  EXPECT_DOUBLE_EQ(c.update(10.0, 0.0, kDt), 7.8);
  EXPECT_DOUBLE_EQ(c.update(-10.0, 0.0, kDt), -7.8);
  // Exactly at the limit: e = 3.9 -> 7.8 V.
  EXPECT_DOUBLE_EQ(c.update(3.9, 0.0, kDt), 7.8);
  // Just inside: e = 3.8 -> 7.6 V.
  EXPECT_NEAR(c.update(3.8, 0.0, kDt), 7.6, 1e-14);
}

TEST(VelocityController, FeedforwardAddsSetpointOverK) {
  VelocityControllerParams p = p_only();
  p.feedforward_v_s_per_rad = 1.0 / 2.2;
  VelocityController c(p);
  // On target: u = 1.1/2.2 = 0.5 V, the voltage whose steady state is 1.1 rad/s.
  EXPECT_NEAR(c.update(1.1, 1.1, kDt), 0.5, 1e-15);
  // Plus P: 0.5 + 2*(1.1 - 0.6) = 1.5 V.
  EXPECT_NEAR(c.update(1.1, 0.6, kDt), 1.5, 1e-14);
  // Feedforward saturates too: 20/2.2 = 9.09 V -> 7.8 V.
  EXPECT_DOUBLE_EQ(c.update(20.0, 20.0, kDt), 7.8);
}

TEST(VelocityController, IntegratesErrorInVolts) {
  VelocityControllerParams p = p_only();
  p.ki_v_per_rad = 10.0;
  VelocityController c(p);
  // e = 0.5, dt = 0.01: integral += 10*0.5*0.01 = 0.05 V per step.
  EXPECT_NEAR(c.update(1.0, 0.5, kDt), 1.0 + 0.05, 1e-14);  // P 1.0 + I 0.05
  EXPECT_NEAR(c.update(1.0, 0.5, kDt), 1.0 + 0.10, 1e-14);
  EXPECT_NEAR(c.integral_v(), 0.10, 1e-14);
  // On target the integral holds the output: u = 0 + 0.10 V.
  EXPECT_NEAR(c.update(1.0, 1.0, kDt), 0.10, 1e-14);
  c.reset();
  EXPECT_EQ(c.integral_v(), 0.0);
  EXPECT_EQ(c.update(1.0, 1.0, kDt), 0.0);
}

TEST(VelocityController, IntegralStaysZeroWhenProportionalPartAloneSaturates) {
  VelocityControllerParams p = p_only();
  p.ki_v_per_rad = 10.0;
  VelocityController c(p);
  // Setpoint far beyond reach, wheel stalled (measured 0) for 10 s: e = 100,
  // P = 200 V is saturated from the first step, and every integral candidate
  // (10*100*0.01 = 10 V more each step) would push further: none is taken.
  for (int i = 0; i < 1000; ++i) ASSERT_DOUBLE_EQ(c.update(100.0, 0.0, kDt), 7.8) << i;
  // A naive integrator would now hold ki*e*T = 10*100*10 = 10000 V.
  EXPECT_EQ(c.integral_v(), 0.0);

  // The setpoint drops to 0 while the wheel still turns at 1 rad/s: e = -1,
  // P = -2 V, integral 0 - 10*1*0.01 = -0.1 V: u = -2.1 V at the first step.
  // (Naive: 10000 - 2 - 0.1 = 9997.9 V, stuck at +7.8 V for
  // (10000 - 9.8)/0.1 = 99902 more steps, about 1000 s.)
  EXPECT_NEAR(c.update(0.0, 1.0, kDt), -2.1, 1e-12);
  EXPECT_NEAR(c.integral_v(), -0.1, 1e-12);
}

TEST(VelocityController, IntegralStopsAtTheLimitMinusProportionalPart) {
  VelocityControllerParams p = p_only();
  p.ki_v_per_rad = 10.0;
  VelocityController c(p);
  // Stalled wheel, setpoint 2.95 rad/s for 10 s: P = 2*2.95 = 5.9 V, each step
  // offers 10*2.95*0.01 = 0.295 V more. Accepted while 5.9 + 0.295*n <= 7.8,
  // i.e. n <= 6.44: six steps, 6*0.295 = 1.77 V; the 7th (2.065 V, total
  // 7.965 V > 7.8) and every later one is refused. Output: 5.9 + 1.77 = 7.67 V.
  double u = 0.0;
  for (int i = 0; i < 1000; ++i) {
    u = c.update(2.95, 0.0, kDt);
    ASSERT_LE(u, 7.8) << i;
    ASSERT_LE(c.integral_v(), 7.8 - 5.9) << i;  // the bound conditional integration keeps
  }
  // Tolerance: six additions of 0.295, rounding ~1e-15.
  EXPECT_NEAR(c.integral_v(), 1.77, 1e-12);  // naive: 10*2.95*10 = 295 V
  EXPECT_NEAR(u, 7.67, 1e-12);

  // The setpoint drops to 1 rad/s with the wheel at 1.5 rad/s: e = -0.5,
  // P = -1 V, integral 1.77 - 10*0.5*0.01 = 1.72 V: u = 0.72 V at once, and
  // 0.05 V less each following step. (Naive: 295 - 1 - 0.05 = 293.95 V, saturated
  // at 7.8 V for (295 - 8.8)/0.05 = 5724 steps.)
  EXPECT_NEAR(c.update(1.0, 1.5, kDt), 0.72, 1e-12);
  EXPECT_NEAR(c.update(1.0, 1.5, kDt), 0.67, 1e-12);
}

TEST(VelocityController, IntegralDoesNotWindUpNegatively) {
  VelocityControllerParams p = p_only();
  p.ki_v_per_rad = 10.0;
  VelocityController c(p);
  // Mirror image: e = -3 with the wheel stalled: P = -6 V, candidates -0.3 V per
  // step are accepted while -6 - 0.3*n >= -7.8 (n <= 6, or 5 if the rounded sum
  // lands just beyond -1.8), so the integral ends in [-1.8, -1.5], never
  // near the naive 10*(-3)*5 = -150 V.
  for (int i = 0; i < 500; ++i) ASSERT_GE(c.update(-3.0, 0.0, kDt), -7.8);
  EXPECT_GE(c.integral_v(), -1.8 - 1e-9);
  EXPECT_LE(c.integral_v(), -1.5 + 1e-9);
}

TEST(VelocityController, IntegratesWhileSaturatedIfTheErrorPullsBack) {
  VelocityControllerParams p = p_only();
  p.ki_v_per_rad = 10.0;
  p.feedforward_v_s_per_rad = 1.0 / 2.2;
  VelocityController c(p);
  // Saturated low with a positive error: setpoint -30, measured -31, e = +1:
  // ff = -30/2.2 = -13.636 V, P = +2 V, sum -11.636 V -> output -7.8 V. The
  // candidate integral +10*1*0.01 = +0.1 V pulls away from -7.8, so it is taken.
  EXPECT_DOUBLE_EQ(c.update(-30.0, -31.0, kDt), -7.8);
  EXPECT_NEAR(c.integral_v(), 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(c.update(-30.0, -31.0, kDt), -7.8);
  EXPECT_NEAR(c.integral_v(), 0.2, 1e-12);
  // Saturated low with a negative error (measured -29, e = -1) is refused.
  EXPECT_DOUBLE_EQ(c.update(-30.0, -29.0, kDt), -7.8);
  EXPECT_NEAR(c.integral_v(), 0.2, 1e-12);
}

}  // namespace

namespace {

TEST(VelocityController, NonFiniteInputCommandsZeroAndLeavesTheIntegralClean) {
  VelocityControllerParams p = p_only();
  p.ki_v_per_rad = 10.0;
  VelocityController c(p);
  // One normal step: e = 1, integral = 10*1*0.01 = 0.1 V, u = 2*1 + 0.1 = 2.1 V.
  EXPECT_NEAR(c.update(1.0, 0.0, kDt), 2.1, 1e-12);
  EXPECT_EQ(c.update(1.0, std::nan(""), kDt), 0.0);
  EXPECT_EQ(c.update(HUGE_VAL, 0.0, kDt), 0.0);
  EXPECT_NEAR(c.integral_v(), 0.1, 1e-12);
  // And it goes on from where it was: integral 0.2 V, u = 2 + 0.2 = 2.2 V.
  EXPECT_NEAR(c.update(1.0, 0.0, kDt), 2.2, 1e-12);
}

}  // namespace
