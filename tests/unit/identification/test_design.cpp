// The controller proposal against hand arithmetic (course §3.4).
#include <gtest/gtest.h>

#include <cmath>

#include "ddsbot_identification/design.hpp"
#include "ddsbot_identification/predict.hpp"
#include "seed_robot.hpp"

namespace ddsbot::testing {
namespace {

using core::MotorParams;

core::PerWheel<MotorParams> both(MotorParams m) { return {{m, m}}; }

TEST(Design, CourseMotorGetsTheCoursesGain) {
  // K*Kp >= 0.8/0.2 = 4: Kp >= 4/2.2 = 1.818182; +5 % = 1.909091; two
  // digits up: 2.0, the course's choice. K*Kp = 4.4: 4.4/5.4 = 0.814815 of the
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

// The course's step predicted without noise, for a proposal on motor m.
sysid::Prediction quiet_step(const sysid::Proposal& p, MotorParams m) {
  core::RobotParams robot = seed_robot();
  robot.motors = both(m);
  core::ControllerSettings settings;
  settings.kp_v_s_per_rad = p.kp_v_s_per_rad;
  settings.ki_v_per_rad = p.ki_v_per_rad;
  settings.setpoint_timeout_s = 0.5;
  core::SimulationParams quiet;
  quiet.ground_truth_substeps = 1;
  return sysid::predict_closed_loop(robot, both(m), settings, quiet, sysid::seed_step_segments(),
                                    sysid::kCourseStepDuration_s);
}

const sysid::DesignLimits kLimits{1000.0, 10000.0};

bool has(const std::vector<std::string>& lines, const std::string& fragment) {
  for (const std::string& line : lines) {
    if (line.find(fragment) != std::string::npos) return true;
  }
  return false;
}

TEST(Design, AnUnstableOrSaturatingProposalIsRefused) {
  // --gain 2.2 --sigma 5 --fraction 0.99 once proposed Kp = 48 and said
  // "paste into your graph config". K*Kp = 99*1.05 -> Kp = 47.25, up: 48.
  // a = exp(-0.05) = 0.9512294; 0.9512294 - 0.0487706*105.6 = -4.198943: the
  // error grows fourfold a tick. And 48 V asked of a 7.8 V battery.
  sysid::DesignSpec spec;
  spec.steady_state_fraction = 0.99;
  const MotorParams course_motor{2.2, 5.0};
  const sysid::Proposal p = sysid::propose(both(course_motor), 0.01, spec);
  EXPECT_NEAR(p.kp_v_s_per_rad, 48.0, 1e-9);
  EXPECT_NEAR(p.wheels[core::Side::left].contraction, -4.198943, 1e-6);
  const std::vector<std::string> why = sysid::refusals(p, quiet_step(p, course_motor), false, kLimits);
  EXPECT_TRUE(has(why, "left wheel: the sampled loop is unstable")) << why.front();
  EXPECT_TRUE(has(why, "left wheel: the 1 rad/s step saturates")) << why.front();
  // The course's own proposal (Kp = 2.0) is fine.
  const sysid::Proposal fine = sysid::propose(both(course_motor), 0.01);
  EXPECT_TRUE(sysid::refusals(fine, quiet_step(fine, course_motor), false, kLimits).empty());
}

TEST(Design, AGainOutsideItsDeclaredRangeIsRefused) {
  // --gain 1e-6: Kp = 4/1e-6*1.05 = 4.2e6, far above the declared 1000.
  const MotorParams weak{1e-6, 5.0};
  const sysid::Proposal p = sysid::propose(both(weak), 0.01);
  EXPECT_NEAR(p.kp_v_s_per_rad, 4.2e6, 1.0);
  EXPECT_TRUE(has(sysid::refusals(p, quiet_step(p, weak), false, kLimits),
                  "Kp = 4.2e+06 is above controller.kp_v_s_per_rad's range (<= 1000)"));
}

}  // namespace
}  // namespace ddsbot::testing
