// The controller proposal against hand arithmetic (seed 3.4).
#include <gtest/gtest.h>

#include <cmath>

#include "ddsbot_sysid/design.hpp"

namespace ddsbot::testing {
namespace {

using core::MotorParams;

core::PerWheel<MotorParams> both(MotorParams m) { return {{m, m}}; }

TEST(Design, SeedMotorGetsTheSeedsGain) {
  // K*Kp >= 0.8/0.2 = 4: Kp >= 4/2.2 = 1.818182; +5 % = 1.909091; two
  // digits up: 2.0, the seed's choice. K*Kp = 4.4: 4.4/5.4 = 0.814815 of the
  // setpoint; continuous pole sigma*(1 + 4.4) = 27 1/s, 1/27 = 0.037037 s;
  // sampled: a = exp(-0.05) = 0.951229424501, contraction
  // a - (1 - a)*4.4 = 0.736638892304 per tick.
  const sysid::Proposal p = sysid::propose(both({2.2, 5.0}), 0.01);
  EXPECT_NEAR(p.kp_minimum_v_s_per_rad, 1.818181818182, 1e-11);
  EXPECT_DOUBLE_EQ(p.kp_v_s_per_rad, 2.0);
  EXPECT_EQ(p.ki_v_per_rad, 0.0);
  const sysid::WheelDesign& w = p.wheels[core::Side::left];
  EXPECT_NEAR(w.loop_gain, 4.4, 1e-12);
  EXPECT_NEAR(w.steady_state_fraction, 0.814814814815, 1e-12);
  EXPECT_NEAR(w.time_constant_s, 0.037037037037, 1e-12);
  EXPECT_NEAR(w.contraction, 0.736638892304, 1e-12);
  EXPECT_TRUE(p.warnings.empty());
}

TEST(Design, TheWeakerWheelSetsTheSharedGain) {
  // K = 1.8 needs Kp >= 4/1.8 = 2.2222; +5 % = 2.3333; up: 2.4. The other
  // wheel (K = 2.6) then has K*Kp = 6.24: 6.24/7.24 = 0.861878.
  const sysid::Proposal p = sysid::propose({{MotorParams{1.8, 4.0}, MotorParams{2.6, 6.0}}}, 0.01);
  EXPECT_NEAR(p.kp_v_s_per_rad, 2.4, 1e-12);
  EXPECT_NEAR(p.wheels[core::Side::left].steady_state_fraction, 4.32 / 5.32, 1e-12);
  EXPECT_NEAR(p.wheels[core::Side::right].steady_state_fraction, 0.861878453039, 1e-12);
}

TEST(Design, AHigherFractionNeedsAHigherGain) {
  // 0.9: K*Kp >= 9: 9/2.2 = 4.0909; +5 % = 4.2955; up: 4.3.
  sysid::DesignSpec spec;
  spec.steady_state_fraction = 0.9;
  EXPECT_NEAR(sysid::propose(both({2.2, 5.0}), 0.01, spec).kp_v_s_per_rad, 4.3, 1e-12);
}

TEST(Design, PiZeroCancelsTheMotorPole) {
  // Kp as for P (2.0), Ki = Kp*sigma = 10 V/rad: loop K*sigma*Kp/s = 22/s,
  // closed-loop time constant 1/22 = 0.0454545 s, no steady-state error.
  sysid::DesignSpec spec;
  spec.pi = true;
  sysid::Proposal p = sysid::propose(both({2.2, 5.0}), 0.01, spec);
  EXPECT_DOUBLE_EQ(p.kp_v_s_per_rad, 2.0);
  EXPECT_NEAR(p.ki_v_per_rad, 10.0, 1e-12);
  EXPECT_NEAR(p.wheels[core::Side::left].time_constant_s, 1.0 / 22.0, 1e-12);
  EXPECT_EQ(p.wheels[core::Side::left].steady_state_fraction, 1.0);
  EXPECT_TRUE(std::isnan(p.wheels[core::Side::left].contraction));  // a P loop's figure
  // An asked time constant of 50 ms: Kp = 1/(2.2*5*0.05) = 1.818; up: 1.9;
  // Ki = 1.9*5 = 9.5.
  spec.pi_time_constant_s = 0.05;
  p = sysid::propose(both({2.2, 5.0}), 0.01, spec);
  EXPECT_NEAR(p.kp_v_s_per_rad, 1.9, 1e-12);
  EXPECT_NEAR(p.ki_v_per_rad, 9.5, 1e-12);
}

TEST(Design, WarnsOfAGainTheSampledLoopRingsWith) {
  // sigma = 50: a = exp(-0.5) = 0.606531, and the proposal Kp = 2.0 gives
  // 0.606531 - 0.393469*4.4 = -1.124734 < 0: it alternates (and diverges).
  const sysid::Proposal p = sysid::propose(both({2.2, 50.0}), 0.01);
  EXPECT_NEAR(p.wheels[core::Side::left].contraction, -1.124734, 1e-6);
  EXPECT_FALSE(p.warnings.empty());
}

TEST(Design, RoundsUpToTwoSignificantDigits) {
  EXPECT_NEAR(sysid::round_up_two_digits(1.909), 2.0, 1e-12);
  EXPECT_NEAR(sysid::round_up_two_digits(0.4772), 0.48, 1e-12);
  EXPECT_NEAR(sysid::round_up_two_digits(123.4), 130.0, 1e-9);
  EXPECT_NEAR(sysid::round_up_two_digits(2.0), 2.0, 1e-12);
  EXPECT_NEAR(sysid::round_up_two_digits(0.1 * 3.0), 0.3, 1e-12);  // 0.30000000000000004
}

TEST(Design, RefusesMeaninglessInput) {
  EXPECT_THROW(sysid::propose(both({0.0, 5.0}), 0.01), std::invalid_argument);
  sysid::DesignSpec spec;
  spec.steady_state_fraction = 1.0;
  EXPECT_THROW(sysid::propose(both({2.2, 5.0}), 0.01, spec), std::invalid_argument);
}

}  // namespace
}  // namespace ddsbot::testing
