// DiffDrivePlant: the simulated robot against the analytic step response of
// omega(s)/V(s) = K*sigma/(s + sigma), its integer encoder, and its true pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "ddsbot_core/diff_drive_plant.hpp"

namespace {

using ddsbot::core::DiffDrivePlant;
using ddsbot::core::PerWheel;
using ddsbot::core::RobotParams;
using ddsbot::core::Side;
using ddsbot::core::SimulationParams;

constexpr double kK = 2.2;
constexpr double kSigma = 5.0;
constexpr double kBattery = 7.8;
constexpr int kPwmMax = 255;
constexpr int kCounts = 3200;
constexpr double kDt = 0.01;
constexpr double kRadius = 0.035;
constexpr double kBase = 0.20;
constexpr double kPi = 3.14159265358979323846;
constexpr double kCountRad = 2.0 * kPi / kCounts;  // one count: 0.0019634954 rad

RobotParams robot() {
  RobotParams p;
  for (Side side : {Side::left, Side::right}) p.motors[side] = {kK, kSigma};
  p.pwm = {kBattery, kPwmMax};
  p.wheel_radius_m = kRadius;
  p.wheel_base_m = kBase;
  p.counts_per_rev = kCounts;
  p.sample_period_s = kDt;
  return p;
}

SimulationParams simulation() {
  SimulationParams s;
  s.ground_truth_substeps = 20;
  return s;  // noise off
}

PerWheel<double> both(double left, double right) {
  PerWheel<double> v;
  v[Side::left] = left;
  v[Side::right] = right;
  return v;
}

// Analytic step response from rest, voltage V applied from t0 (tau = t - t0 >= 0).
double omega_step(double v, double tau) { return kK * v * (1.0 - std::exp(-kSigma * tau)); }
double theta_step(double v, double tau) {
  return kK * v * (tau - (1.0 - std::exp(-kSigma * tau)) / kSigma);
}

TEST(DiffDrivePlant, StepResponseMatchesAnalyticSolutionAtEveryTick) {
  // Duty 100 is exactly representable: V = 7.8*100/255 = 3.0588235294 V, so the
  // PWM passes it unchanged and K*V = 6.7294117647 rad/s.
  const double v = kBattery * 100.0 / kPwmMax;
  const double kv = kK * v;
  DiffDrivePlant plant(robot(), simulation());
  constexpr std::uint64_t kStepTick = 100;  // t0 = 1.00 s
  std::int64_t previous_counts = 0;
  double previous_theta = 0.0;
  for (std::uint64_t k = 0; k < 400; ++k) {
    // The voltage requested while the plant is at tick k is held over
    // [k*dt, (k+1)*dt]: a request at tick 100 starts the step at t0 = 1.00 s.
    const double request = k >= kStepTick ? v : 0.0;
    plant.step(both(request, request));
    const std::uint64_t now = k + 1;
    ASSERT_EQ(plant.tick(), now);
    // tau counted in ticks, so that t - t0 carries no rounding of t0.
    const double tau = now > kStepTick ? static_cast<double>(now - kStepTick) * kDt : 0.0;
    const double omega = omega_step(v, tau);
    const double theta = theta_step(v, tau);
    for (Side side : {Side::left, Side::right}) {
      const auto& r = plant.reading(side);
      SCOPED_TRACE(testing::Message() << "tick " << now << " side " << static_cast<int>(side));
      EXPECT_NEAR(r.applied_voltage_v, request, 1e-15);
      // Exact ZOH composition: only rounding, 1e-9 of K*V (6.7e-9 rad/s) is generous.
      EXPECT_NEAR(r.true_velocity_rad_s, omega, 1e-9 * kv);
      EXPECT_NEAR(r.true_position_rad, theta, 1e-9 * kv);
      // Encoder: floor(theta*3200/(2*pi)). Only when the analytic count lies
      // within 1e-6 count of an edge may rounding put the plant on the other side.
      const double exact_counts = theta / kCountRad;
      const double expected_counts = std::floor(exact_counts);
      const double edge_distance =
          std::min(exact_counts - expected_counts, expected_counts + 1.0 - exact_counts);
      if (edge_distance > 1e-6) {
        EXPECT_EQ(r.counts, static_cast<std::int64_t>(expected_counts));
      } else {
        EXPECT_LE(std::llabs(r.counts - static_cast<std::int64_t>(std::llround(exact_counts))), 1);
      }
      EXPECT_DOUBLE_EQ(r.position_rad, static_cast<double>(r.counts) * kCountRad);
      // Published velocity: counts difference over the tick, in rad/s.
      EXPECT_NEAR(r.velocity_rad_s,
                  static_cast<double>(r.counts - previous_counts) * kCountRad / kDt, 1e-9);
      // It differs from the true mean speed over the tick, (theta_k - theta_{k-1})/dt,
      // by strictly less than one count per tick: 2*pi/3200/0.01 = 0.196 rad/s.
      EXPECT_LT(std::fabs(r.velocity_rad_s - (theta - previous_theta) / kDt), kCountRad / kDt);
    }
    previous_counts = plant.reading(Side::left).counts;
    previous_theta = theta;
  }
  // After 3 s = 15 time constants the speed is K*V*(1 - e^-15) = 6.72941 (e^-15 = 3e-7).
  EXPECT_NEAR(plant.reading(Side::left).true_velocity_rad_s, kv, 1e-5);
  // theta(3 s) = 6.7294117647*(3 - 0.2*(1 - e^-15)) = 6.7294117647*2.80000006 = 18.8423534 rad,
  // i.e. floor(18.8423534/0.0019634954) = floor(9596.33) = 9596 counts.
  EXPECT_EQ(plant.reading(Side::left).counts, 9596);
}

TEST(DiffDrivePlant, AtRestWithZeroVoltage) {
  DiffDrivePlant plant(robot(), simulation());
  for (int i = 0; i < 50; ++i) plant.step(both(0.0, 0.0));
  EXPECT_EQ(plant.tick(), 50u);
  // 50 ticks of 10 ms: stamp = 50*10'000'000 ns.
  EXPECT_EQ(plant.stamp_ns(), 500'000'000);
  EXPECT_EQ(plant.period_ns(), 10'000'000);
  for (Side side : {Side::left, Side::right}) {
    EXPECT_EQ(plant.reading(side).counts, 0);
    EXPECT_EQ(plant.reading(side).true_velocity_rad_s, 0.0);
  }
  EXPECT_EQ(plant.true_pose().x_m, 0.0);
  EXPECT_EQ(plant.true_pose().y_m, 0.0);
  EXPECT_EQ(plant.true_pose().phi_rad, 0.0);
}

TEST(DiffDrivePlant, AppliesQuantizedAndSaturatedVoltage) {
  DiffDrivePlant plant(robot(), simulation());
  // 1.0 V -> duty round(255/7.8) = round(32.69) = 33 -> 33*7.8/255 = 1.0094117647 V;
  // -20 V saturates at duty -255 -> -7.8 V.
  plant.step(both(1.0, -20.0));
  EXPECT_NEAR(plant.reading(Side::left).applied_voltage_v, 33.0 * 7.8 / 255.0, 1e-15);
  EXPECT_NEAR(plant.reading(Side::right).applied_voltage_v, -7.8, 1e-15);
  // And the motor responds to the applied, not the requested voltage:
  // omega(dt) = K*V*(1 - e^-0.05) = 2.2*1.0094117647*0.0487705755 = 0.1083051 rad/s.
  EXPECT_NEAR(plant.reading(Side::left).true_velocity_rad_s,
              2.2 * (33.0 * 7.8 / 255.0) * 0.048770575499286, 1e-12);
}

TEST(DiffDrivePlant, EqualWheelsDriveStraightAlongX) {
  DiffDrivePlant plant(robot(), simulation());
  // Duty 98 (exact): V = 7.8*98/255 = 2.9976470588 V, K*V = 6.5948235294 rad/s.
  const double v = kBattery * 98.0 / kPwmMax;
  for (int i = 0; i < 200; ++i) plant.step(both(v, v));
  const double theta = plant.reading(Side::left).true_position_rad;
  // Both wheels turn the same: ds = r*theta, dphi = 0, so x = r*theta, y = phi = 0.
  EXPECT_NEAR(plant.true_pose().x_m, kRadius * theta, 1e-12);
  EXPECT_NEAR(plant.true_pose().y_m, 0.0, 1e-15);
  EXPECT_NEAR(plant.true_pose().phi_rad, 0.0, 1e-15);
  // theta(2 s) from rest: 6.5948235294*(2 - 0.2*(1 - e^-10)) = 6.5948235294*1.80000908
  // = 11.870742 rad. Tolerance: rounding of 200*20 exact substeps, 1e-9.
  EXPECT_NEAR(theta, kK * v * (2.0 - 0.2 * (1.0 - std::exp(-10.0))), 1e-9);
  EXPECT_NEAR(theta, 11.870742234, 1e-8);
}

TEST(DiffDrivePlant, OppositeWheelsSpinInPlaceCounterClockwise) {
  DiffDrivePlant plant(robot(), simulation());
  // Left backwards, right forwards: counter-clockwise (phi > 0), no translation.
  for (int i = 0; i < 100; ++i) plant.step(both(-2.0, 2.0));
  const double theta_right = plant.reading(Side::right).true_position_rad;
  EXPECT_NEAR(plant.reading(Side::left).true_position_rad, -theta_right, 1e-12);
  // phi = (dr - dl)/b = 2*r*theta/b.
  EXPECT_GT(plant.true_pose().phi_rad, 0.0);
  EXPECT_NEAR(plant.true_pose().phi_rad, 2.0 * kRadius * theta_right / kBase, 1e-12);
  EXPECT_NEAR(plant.true_pose().x_m, 0.0, 1e-12);
  EXPECT_NEAR(plant.true_pose().y_m, 0.0, 1e-12);
}

TEST(DiffDrivePlant, ConstantWheelSpeedsTraceACircle) {
  // Both wheels have the same dynamics and start at rest, so voltages in the
  // ratio 1:3 keep the wheel speeds in the ratio 1:3 at every instant: the
  // path has constant curvature, R = b/2*(wr + wl)/(wr - wl) = 0.1*(1+3)/(3-1) = 0.2 m,
  // even while the wheels accelerate.
  DiffDrivePlant plant(robot(), simulation());
  const double vl = kBattery * 25.0 / kPwmMax;  // duty 25 and 75: exact, ratio 1:3
  const double vr = kBattery * 75.0 / kPwmMax;
  for (int i = 0; i < 300; ++i) plant.step(both(vl, vr));
  const double dl = kRadius * plant.reading(Side::left).true_position_rad;
  const double dr = kRadius * plant.reading(Side::right).true_position_rad;
  const double phi = (dr - dl) / kBase;
  const double radius = 0.5 * kBase * (dr + dl) / (dr - dl);
  EXPECT_NEAR(radius, 0.2, 1e-12);
  EXPECT_NEAR(plant.true_pose().phi_rad, phi, 1e-12);
  // Exact arc integration: x = R*sin(phi), y = R*(1 - cos(phi)).
  EXPECT_NEAR(plant.true_pose().x_m, radius * std::sin(phi), 1e-12);
  EXPECT_NEAR(plant.true_pose().y_m, radius * (1.0 - std::cos(phi)), 1e-12);
}

}  // namespace

namespace {

TEST(NoiseParams, StdDevIsTheCoursesBandLimitedWhiteNoise) {
  ddsbot::core::NoiseParams noise{false, 1e-4, 0.01, 1};
  EXPECT_EQ(noise.std_rad_s(), 0.0);  // disabled
  noise.enabled = true;
  // Simulink's band-limited white noise: variance = power / Ts = 1e-4 / 0.01 = 0.01.
  EXPECT_NEAR(noise.std_rad_s(), 0.1, 1e-15);
}

TEST(DiffDrivePlant, NoiseIsSeededAndReachesTheEncoders) {
  SimulationParams noisy = simulation();
  noisy.noise = {true, 1e-4, 0.01, 7};
  DiffDrivePlant a(robot(), noisy);
  DiffDrivePlant b(robot(), noisy);
  DiffDrivePlant quiet(robot(), simulation());
  for (int i = 0; i < 100; ++i) {
    a.step(both(2.0, 2.0));
    b.step(both(2.0, 2.0));
    quiet.step(both(2.0, 2.0));
  }
  // Same seed, same path; the noise moved the wheels (0.1 rad/s std over 1 s
  // integrates to 0.1*sqrt(100)*0.01 = 0.01 rad std, about 5 counts).
  EXPECT_EQ(a.reading(Side::left).true_position_rad, b.reading(Side::left).true_position_rad);
  EXPECT_NE(a.reading(Side::left).true_position_rad, quiet.reading(Side::left).true_position_rad);
}

}  // namespace

namespace {

TEST(DiffDrivePlant, ReportsWhenEachWheelsCountsLastChanged) {
  // At steady state the wheel turns at w = K*V; between ticks its angle is
  // linear, so the last edge before tick k's stamp t_k is where the angle
  // crossed the boundary b of the current count: t_edge = t_k - (theta_k - b)/w.
  DiffDrivePlant plant(robot(), simulation());
  const double v = kBattery * 100.0 / kPwmMax;           // exactly representable duty
  for (int i = 0; i < 300; ++i) plant.step(both(v, v));  // e^-15: steady
  const auto& r = plant.reading(Side::left);
  const double w = kK * v;
  ASSERT_NEAR(r.true_velocity_rad_s, w, 1e-5);
  const double boundary = static_cast<double>(r.counts) * kCountRad;
  const double t_k = 300 * kDt;
  const double expected_s = t_k - (r.true_position_rad - boundary) / w;
  EXPECT_EQ(r.last_edge_counts, r.counts);
  // Tolerance: the bisection's 0.1 ns, the ns rounding, and w off steady by 1e-5.
  EXPECT_NEAR(static_cast<double>(r.last_edge_stamp_ns) * 1e-9, expected_s, 3e-9);
  EXPECT_GT(r.last_edge_stamp_ns, std::int64_t{299} * 10'000'000);
  // w*dt/q = 6.729*0.01/0.0019635 = 34.27 counts per tick: 34 or 35 edges.
  EXPECT_GE(r.edges, 34u);
  EXPECT_LE(r.edges, 35u);
}

TEST(DiffDrivePlant, APhaseErrorShiftsEveryOtherEdge) {
  // With one channel a quarter count late, odd counts start at (c + 0.25)*q.
  SimulationParams shifted = simulation();
  shifted.quadrature_phase_error = 0.25;
  DiffDrivePlant plant(robot(), shifted);
  const double v = kBattery * 10.0 / kPwmMax;  // slow: 3.4 counts per tick
  for (int i = 0; i < 400; ++i) {
    plant.step(both(v, v));
    const auto& r = plant.reading(Side::left);
    const std::int64_t c = r.counts;
    const double start = (static_cast<double>(c) + (c % 2 != 0 ? 0.25 : 0.0)) * kCountRad;
    const double next = (static_cast<double>(c + 1) + ((c + 1) % 2 != 0 ? 0.25 : 0.0)) * kCountRad;
    ASSERT_GE(r.true_position_rad, start) << "tick " << i;
    ASSERT_LT(r.true_position_rad, next) << "tick " << i;
  }
}

TEST(DiffDrivePlant, ACommandDelayHoldsThePreviousVoltageThatLong) {
  // From rest, 3.06 V requested at tick 0 with a 2 ms delay: the first 2 ms
  // at 0 V, then 8 ms at V. By the closed form from rest over 8 ms:
  // w = K*V*(1 - e^(-sigma*0.008)), theta = K*V*(0.008 - (1 - e^(-0.04))/sigma).
  SimulationParams delayed = simulation();
  delayed.command_delay_s = 0.002;
  DiffDrivePlant plant(robot(), delayed);
  const double v = kBattery * 100.0 / kPwmMax;
  plant.step(both(v, v));
  const double tau = 0.008;
  EXPECT_NEAR(plant.reading(Side::left).true_velocity_rad_s, omega_step(v, tau), 1e-12);
  EXPECT_NEAR(plant.reading(Side::left).true_position_rad, theta_step(v, tau), 1e-12);
  // The next tick starts with 2 ms more of V (the held command), then V again.
  plant.step(both(v, v));
  EXPECT_NEAR(plant.reading(Side::left).true_velocity_rad_s, omega_step(v, 0.018), 1e-12);
}

}  // namespace

namespace {

TEST(DiffDrivePlant, TrueMotorsOverrideTheRobotsModel) {
  // 2 V is 2/7.8*255 = 65.38 steps, applied as 65/255*7.8 = 1.988235294 V.
  // After 1 s from rest, the left wheel's true K = 1.5 gives
  //   1.5*1.988235294*(1 - e^-5) = 2.982352941*0.993262053 = 2.962258 rad/s,
  // the right wheel, left at the robot's model K = 2.2,
  //   2.2*1.988235294*0.993262053 = 4.344645 rad/s.
  SimulationParams s = simulation();
  PerWheel<ddsbot::core::MotorParams> true_motors;
  true_motors[Side::left] = {1.5, kSigma};
  true_motors[Side::right] = {kK, kSigma};
  s.true_motors = true_motors;
  DiffDrivePlant plant(robot(), s);
  for (int i = 0; i < 100; ++i) plant.step(both(2.0, 2.0));
  EXPECT_NEAR(plant.reading(Side::left).true_velocity_rad_s, 2.962258, 1e-6);
  EXPECT_NEAR(plant.reading(Side::right).true_velocity_rad_s, 4.344645, 1e-6);
}

}  // namespace
