// The closed-loop prediction against closed forms: the P loop's fixed point
// K*Kp/(1 + K*Kp), its tick-by-tick recurrence, and the step metrics of a
// known sequence.
#include <gtest/gtest.h>

#include <cmath>

#include "ddsbot_identification/predict.hpp"
#include "seed_robot.hpp"

namespace ddsbot::testing {
namespace {

using core::Side;

core::ControllerSettings p_control(double kp) {
  core::ControllerSettings s;
  s.kp_v_s_per_rad = kp;
  s.setpoint_timeout_s = 0.5;
  s.setpoint_source = core::ReferenceSource::any;
  s.velocity_estimator = core::VelocityEstimatorKind::difference;
  return s;
}

core::SimulationParams quiet() {
  core::SimulationParams s;
  s.ground_truth_substeps = 1;
  return s;
}

// A robot whose quantization is negligible: PWM steps of 7.8e-6 V, encoder
// counts of 2*pi/2^30 = 5.9e-9 rad (5.9e-7 rad/s per count at 10 ms).
core::RobotParams fine_robot() {
  core::RobotParams robot = seed_robot();
  robot.pwm.pwm_max = 1'000'000;
  robot.counts_per_rev = 1 << 30;
  return robot;
}

sysid::Prediction seed_step(const core::RobotParams& robot, double kp,
                            const core::SimulationParams& simulation = quiet()) {
  return sysid::predict_closed_loop(robot, robot.motors, p_control(kp), simulation,
                                    sysid::seed_step_segments(), sysid::kCourseStepDuration_s);
}

TEST(Predict, FollowsTheSampledLoopsRecurrenceTickByTick) {
  // The controller measures the difference quotient, the mean speed over the
  // tick, so the sampled loop has two states: the true speed w and the
  // measured m. With u_k = Kp*(r_k - m_k) held over the tick (ZOH),
  // a = exp(-sigma*dt) and b = (1 - a)/(sigma*dt):
  //   w_{k+1} = K*u_k + (w_k - K*u_k)*a
  //   m_{k+1} = K*u_k + (w_k - K*u_k)*b
  // (state 0 has no previous one: no measurement, u_0 = 0). Its fixed point
  // is w = m = K*Kp/(1 + K*Kp)*r = 4.4/5.4 = 0.814815 for K = 2.2, Kp = 2.
  // Quantization: PWM rounding <= 3.9e-6 V plus Kp*5.9e-7 = 1.2e-6 V from the
  // encoder, i.e. <= 5.1e-6 V per tick, moves w by <= (1 - a)*K*5.1e-6 =
  // 5.5e-7 rad/s per tick; the loop's eigenvalues (0.689 and 0.154) sum
  // those to < 5.5e-7/(1 - 0.689) = 1.8e-6 rad/s: tolerance 1e-5.
  const double K = 2.2, sigma = 5.0, kp = 2.0, dt = 0.01;
  const double a = std::exp(-sigma * dt);
  const double b = (1.0 - a) / (sigma * dt);
  const sysid::Prediction p = seed_step(fine_robot(), kp);
  const sysid::WheelPrediction& w = p.wheels[Side::left];
  ASSERT_EQ(w.t_s.size(), 401u);  // ticks 0 .. 400, as the plant's trace
  std::vector<double> recurrence{0.0};
  double true_w = 0.0, measured = 0.0;
  for (std::size_t k = 0; k + 1 < w.t_s.size(); ++k) {
    // The scenario's step: 0 until 1 s, 1 rad/s until 4 s, then stop.
    const double r = k >= 100 && k < 400 ? 1.0 : 0.0;
    ASSERT_DOUBLE_EQ(w.setpoint_rad_s[k], r) << k;
    const double u = k == 0 ? 0.0 : kp * (r - measured);
    ASSERT_NEAR(w.command_v[k], u, 2.0 * 1e-5) << k;  // Kp times the speed tolerance
    const double excess = true_w - K * u;
    true_w = K * u + excess * a;
    measured = K * u + excess * b;
    recurrence.push_back(true_w);
    ASSERT_NEAR(w.true_velocity_rad_s[k + 1], true_w, 1e-5) << k + 1;
    ASSERT_NEAR(w.velocity_rad_s[k + 1], measured, 1e-5) << k + 1;
  }
  EXPECT_TRUE(std::isnan(w.velocity_rad_s[0]));  // no estimate for the first state

  const sysid::StepMetrics& m = w.metrics;
  ASSERT_TRUE(m.found);
  EXPECT_DOUBLE_EQ(m.step_time_s, 1.0);
  // After 300 ticks the slower eigenvalue has shrunk the transient by
  // 0.689^300 ~ 1e-49: the last second's mean is the fixed point.
  EXPECT_NEAR(m.final_rad_s, 4.4 / 5.4, 1e-5);
  EXPECT_NEAR(m.steady_state_error_rad_s, 1.0 / 5.4, 1e-5);
  // Rise time from the recurrence: its 10 % and 90 % crossings, linearly
  // interpolated between ticks.
  const double final_rad_s = 4.4 / 5.4;
  const auto crossing = [&](double level) {
    std::size_t k = 100;
    while (recurrence[k] < level) ++k;
    return 0.01 * (static_cast<double>(k) - 1.0 +
                   (level - recurrence[k - 1]) / (recurrence[k] - recurrence[k - 1]));
  };
  EXPECT_NEAR(m.rise_time_s, crossing(0.9 * final_rad_s) - crossing(0.1 * final_rad_s), 1e-4);
  // 2 V at the step, nowhere near the 7.8 V battery; no noise, no spread.
  EXPECT_NEAR(m.peak_voltage_v, 2.0, 1e-5);
  EXPECT_FALSE(m.saturates);
  EXPECT_LT(m.command_noise_rms_v, 1e-4);
}

// A sequence whose figures are known: y_k = F*(1 - c^j), j = k - 100 ticks
// after a step at 1 s, with F = 4.4/5.4 and c = a - (1 - a)*K*Kp =
// 0.7366388923 (the first-order sampled P loop's contraction, K = 2.2,
// Kp = 2, sigma = 5, dt = 0.01).
//   10 %: 1 - c^j = 0.1 between j = 0 and 1, at 0.1/(1 - c) = 0.379707 of it
//   90 %: c^j = 0.1 between j = 7 (c^7 = 0.117702) and 8, at
//         (c^7 - 0.1)/(c^7*(1 - c)) = 0.571057 of it
//   rise = (7.571057 - 0.379707)*10 ms = 71.9135 ms
//   5 % band: c^j <= 0.05 from j = ln(0.05)/ln(c) = 9.80 -> 10: 100 ms.
TEST(StepMetrics, OfAFirstOrderSequence) {
  const double F = 4.4 / 5.4;
  const double c = std::exp(-0.05) - (1.0 - std::exp(-0.05)) * 4.4;
  sysid::WheelPrediction w;
  for (int k = 0; k <= 400; ++k) {
    const double y = k <= 100 ? 0.0 : F * (1.0 - std::pow(c, k - 100));
    w.t_s.push_back(0.01 * k);
    w.setpoint_rad_s.push_back(k >= 100 ? 1.0 : 0.0);
    w.true_velocity_rad_s.push_back(y);
    // The command, with +-0.1 V alternating over the last second's 101
    // ticks (51 up, 50 down): standard deviation sqrt(0.01 - (0.1/101)^2)
    // = 0.0999951 V.
    const double noise = k >= 300 ? (k % 2 == 0 ? 0.1 : -0.1) : 0.0;
    w.command_v.push_back(k >= 100 ? 2.0 * (1.0 - y) + noise : 0.0);
  }
  const sysid::StepMetrics m = sysid::step_metrics(w, 7.8);
  ASSERT_TRUE(m.found);
  EXPECT_DOUBLE_EQ(m.step_time_s, 1.0);
  EXPECT_NEAR(m.final_rad_s, F, 1e-12);  // c^200 = 1e-27
  EXPECT_NEAR(m.rise_time_s, 0.0719135005, 1e-9);
  EXPECT_NEAR(m.settling_time_s, 0.10, 1e-12);
  EXPECT_NEAR(m.overshoot_percent, 0.0, 1e-9);
  EXPECT_NEAR(m.command_noise_rms_v, 0.0999950984, 1e-9);
  EXPECT_DOUBLE_EQ(m.peak_voltage_v, 2.0);
  EXPECT_FALSE(m.saturates);
  EXPECT_TRUE(sysid::step_metrics(w, 2.0).saturates);  // 2 V reaches a 2 V battery
}

TEST(Predict, SaturatesWhenTheGainAsksMoreThanTheBattery) {
  // Kp = 10: the first command after the step is 10*(1 - 0) = 10 V > 7.8 V.
  const sysid::Prediction p = seed_step(seed_robot(), 10.0);
  EXPECT_TRUE(p.wheels[Side::left].metrics.saturates);
  EXPECT_DOUBLE_EQ(p.wheels[Side::left].metrics.peak_voltage_v, 7.8);
}

TEST(Predict, BodySegmentsReachEachWheelThroughTheKinematics) {
  // Spin at 0.5 rad/s: wheel speeds -/+ 0.5*(0.20/2)/0.035 = 1.4285714 rad/s.
  core::Segment spin;
  spin.kind = core::SegmentKind::spin;
  spin.duration_s = 0.5;
  spin.angular_rad_s = 0.5;
  const core::RobotParams robot = seed_robot();
  const sysid::Prediction p =
      sysid::predict_closed_loop(robot, robot.motors, p_control(2.0), quiet(), {spin}, 0.5);
  EXPECT_NEAR(p.wheels[Side::left].setpoint_rad_s[10], -1.0 / 0.7, 1e-12);
  EXPECT_NEAR(p.wheels[Side::right].setpoint_rad_s[10], 1.0 / 0.7, 1e-12);
  EXPECT_LT(p.wheels[Side::left].true_velocity_rad_s[40], -1.0);
}

TEST(Predict, NoiseIsSeededAndReachesTheCommand) {
  // The course's noise, 0.1 rad/s on the measured speed, through Kp = 2 is
  // about 0.2 V on the command (the loop feeds part of it back, the
  // quantization adds to it): between 0.1 and 0.4 V. The same seed, the
  // same run; another seed, another.
  core::SimulationParams noisy = quiet();
  noisy.noise = {true, 1e-4, 0.01, 1};
  const sysid::Prediction a = seed_step(seed_robot(), 2.0, noisy);
  const sysid::Prediction again = seed_step(seed_robot(), 2.0, noisy);
  noisy.noise.seed = 2;
  const sysid::Prediction other = seed_step(seed_robot(), 2.0, noisy);
  const double rms = a.wheels[Side::left].metrics.command_noise_rms_v;
  EXPECT_GT(rms, 0.1);
  EXPECT_LT(rms, 0.4);
  EXPECT_EQ(a.wheels[Side::left].command_v, again.wheels[Side::left].command_v);
  EXPECT_NE(a.wheels[Side::left].command_v, other.wheels[Side::left].command_v);
}

}  // namespace
}  // namespace ddsbot::testing
