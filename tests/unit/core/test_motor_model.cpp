// advance_zoh: the exact zero-order-hold solution of the first-order motor
// omega' = sigma*(K*V - omega), checked against its closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "ddsbot_core/motor_model.hpp"

namespace {

using ddsbot::core::advance_zoh;
using ddsbot::core::MotorParams;
using ddsbot::core::MotorState;

constexpr double kK = 2.2;      // rad/(V s), robot.yaml
constexpr double kSigma = 5.0;  // 1/s, robot.yaml

MotorParams motor() { return MotorParams{kK, kSigma}; }

TEST(AdvanceZoh, FromRestMatchesStepResponseClosedForm) {
  // V = 1 V, dt = 0.2 s, sigma*dt = 1:
  //   omega = K*V*(1 - e^-1) = 2.2*0.63212055883 = 1.39066522943
  //   theta = K*V*(dt - (1 - e^-1)/sigma) = 2.2*(0.2 - 0.126424111766) = 0.161866954115
  const MotorState next = advance_zoh(MotorState{}, motor(), 1.0, 0.2);
  // Tolerance: the literals above are given to 11-12 significant digits.
  EXPECT_NEAR(next.velocity_rad_s, 1.39066522943, 1e-10);
  EXPECT_NEAR(next.position_rad, 0.161866954115, 1e-10);
}

TEST(AdvanceZoh, NonzeroInitialStateMatchesClosedForm) {
  // w0 = 3 rad/s, theta0 = 0.5 rad, V = 1 V (w_ss = 2.2), dt = 0.1 s, a = e^-0.5 = 0.60653065971:
  //   omega = 2.2 + (3 - 2.2)*a = 2.2 + 0.8*0.60653065971 = 2.68522452777
  //   theta = 0.5 + 2.2*0.1 + 0.8*(1 - a)/5 = 0.72 + 0.8*0.39346934029/5 = 0.78295509445
  const MotorState next = advance_zoh(MotorState{3.0, 0.5}, motor(), 1.0, 0.1);
  // Tolerance: the literals have 11-12 significant digits.
  EXPECT_NEAR(next.velocity_rad_s, 2.68522452777, 1e-10);
  EXPECT_NEAR(next.position_rad, 0.78295509445, 1e-10);
}

TEST(AdvanceZoh, DecaysExponentiallyWithZeroVoltage) {
  // V = 0: omega = w0*e^(-sigma*t), theta = theta0 + w0*(1 - e^(-sigma*t))/sigma.
  // w0 = -4, t = 0.3: e^-1.5 = 0.22313016015; omega = -0.89252064059,
  // theta = 1 + (-4)*(0.77686983985)/5 = 1 - 0.62149587188 = 0.37850412812
  const MotorState next = advance_zoh(MotorState{-4.0, 1.0}, motor(), 0.0, 0.3);
  EXPECT_NEAR(next.velocity_rad_s, -0.89252064059, 1e-10);
  EXPECT_NEAR(next.position_rad, 0.37850412812, 1e-10);
}

TEST(AdvanceZoh, TwoHalfStepsEqualOneFullStep) {
  // The ZOH solution is a flow: phi(dt/2) o phi(dt/2) = phi(dt) exactly; only
  // double rounding differs (a few ulps of values of order 1: 1e-14).
  const MotorState start{1.7, -0.3};
  const MotorState full = advance_zoh(start, motor(), 3.1, 0.01);
  const MotorState half = advance_zoh(advance_zoh(start, motor(), 3.1, 0.005), motor(), 3.1, 0.005);
  EXPECT_NEAR(half.velocity_rad_s, full.velocity_rad_s, 1e-14);
  EXPECT_NEAR(half.position_rad, full.position_rad, 1e-14);
}

TEST(AdvanceZoh, ManySmallStepsReachSteadyStateKV) {
  // After 10 s = 50 time constants the excess is e^-50 ~ 2e-22 of it: omega = K*V.
  // V = -3 V: K*V = -6.6 rad/s. Position: theta = K*V*(t - (1 - e^-50)/sigma)
  // = -6.6*(10 - 0.2) = -64.68 rad.
  MotorState state;
  for (int i = 0; i < 1000; ++i) state = advance_zoh(state, motor(), -3.0, 0.01);
  // Tolerance: 1000 steps of rounding at ~1e-15 relative on values up to 65.
  EXPECT_NEAR(state.velocity_rad_s, -6.6, 1e-12);
  EXPECT_NEAR(state.position_rad, -64.68, 1e-10);
}

TEST(AdvanceZoh, ZeroStepChangesNothing) {
  const MotorState start{2.5, 4.0};
  const MotorState next = advance_zoh(start, motor(), 7.8, 0.0);
  EXPECT_DOUBLE_EQ(next.velocity_rad_s, 2.5);
  EXPECT_DOUBLE_EQ(next.position_rad, 4.0);
}

}  // namespace
