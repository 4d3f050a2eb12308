// Edge timing against closed forms, and against the difference quotient on
// the simulated motor.
#include <gtest/gtest.h>

#include <cmath>

#include "estimator_trial.hpp"
#include "ddsbot_core/velocity_estimator.hpp"
#include "seed_robot.hpp"

namespace {

using namespace ddsbot::core;

constexpr double kPi = 3.14159265358979323846;
constexpr double kCount = 2.0 * kPi / 3200.0;  // rad per count
constexpr std::int64_t kTickNs = 10'000'000;

// Sample k of a wheel turning at w from count 0 at t = 0: its counts, and the
// time of its last edge (count c is reached at c*q/w).
WheelStateSample constant_speed(std::uint64_t k, double w) {
  const double t = static_cast<double>(k) * 0.01;
  const auto counts = static_cast<std::int64_t>(std::floor(w * t / kCount));
  const std::int64_t before =
      k == 0 ? 0 : static_cast<std::int64_t>(std::floor(w * (t - 0.01) / kCount));
  WheelStateSample s;
  s.seq = k;
  s.stamp_ns = static_cast<std::int64_t>(k) * kTickNs;
  s.counts = counts;
  s.position_rad = static_cast<double>(counts) * kCount;
  s.last_edge_counts = counts;
  s.last_edge_stamp_ns = std::llround(static_cast<double>(counts) * kCount / w * 1e9);
  s.edges = static_cast<std::uint32_t>(counts - before);
  return s;
}

TEST(EdgeTiming, MeasuresAConstantSpeedExactly) {
  // 1.3 rad/s: 6.6 counts per tick. Exact edge times give w to their ns rounding:
  // error <= 2 ns over >= 4 counts (>= 19 ms), w*1e-7: 1.3e-7 rad/s.
  EdgeTimingEstimator e(3200);
  EXPECT_EQ(e.update(constant_speed(0, 1.3)), std::nullopt);  // nothing to measure against
  for (std::uint64_t k = 1; k < 50; ++k) {
    const auto w = e.update(constant_speed(k, 1.3));
    ASSERT_TRUE(w.has_value());
    if (k >= 2) {
      ASSERT_NEAR(*w, 1.3, 2e-7) << "tick " << k;
    }
  }
}

TEST(EdgeTiming, APhaseErrorBetweenChannelsCancels) {
  // Odd counts' edges 0.3 count late: 4 counts apart the shift is the same.
  // (The first few ticks have no edge 4 counts back yet; from tick 8 they do.)
  EdgeTimingEstimator e(3200);
  const double w = 0.7;  // 3.6 counts per tick
  for (std::uint64_t k = 0; k < 60; ++k) {
    WheelStateSample s = constant_speed(k, w);
    const double shift = s.last_edge_counts % 2 != 0 ? 0.3 : 0.0;
    s.last_edge_stamp_ns =
        std::llround((static_cast<double>(s.last_edge_counts) + shift) * kCount / w * 1e9);
    const auto estimate = e.update(s);
    if (k >= 8) {
      ASSERT_NEAR(*estimate, w, 2e-7) << "tick " << k;
    }
  }
}

TEST(EdgeTiming, WithoutEdgesItDecaysToTheBoundThenToZero) {
  EdgeTimingEstimator e(3200, 0.25);
  for (std::uint64_t k = 0; k < 20; ++k) e.update(constant_speed(k, 2.0));
  // The wheel stops dead at tick 19: no more edges. Its last edge was at
  // count c, time c*q/2. At tick k the estimate is at most 1.5*q/(t_k - t_edge).
  const WheelStateSample last = constant_speed(19, 2.0);
  for (std::uint64_t k = 20; k < 60; ++k) {
    WheelStateSample s = last;
    s.seq = k;
    s.stamp_ns = static_cast<std::int64_t>(k) * kTickNs;
    s.edges = 0;
    const double quiet_s = static_cast<double>(s.stamp_ns - last.last_edge_stamp_ns) * 1e-9;
    const double w = *e.update(s);
    if (quiet_s >= 0.25) {
      EXPECT_EQ(w, 0.0) << "tick " << k;  // still for 0.25 s: stopped
    } else {
      EXPECT_LE(w, std::min(2.0 + 1e-6, 1.5 * kCount / quiet_s) + 1e-12) << "tick " << k;
      EXPECT_GT(w, 0.0);
    }
  }
}

TEST(EdgeTiming, IsAtLeastFiveTimesBetterThanTheDifferenceQuotientAtOneRadPerSecond) {
  // The default robot on the simulated motor, one channel 0.1 count late.
  const RobotParams robot = ddsbot::testing::seed_robot();
  SimulationParams simulation;
  simulation.ground_truth_substeps = 20;
  simulation.quadrature_phase_error = 0.1;
  const EstimatorTrial difference =
      run_estimator_trial(robot, simulation, VelocityEstimatorKind::difference, 1.0, 10.0);
  // Edge times in the AVR's micros() steps of 4 us, as the firmware reports them.
  const EstimatorTrial edges =
      run_estimator_trial(robot, simulation, VelocityEstimatorKind::edge_timing, 1.0, 10.0, 4000);
  // The difference quotient is off by up to a count per tick: q/dt = 0.196
  // rad/s, uniformly, so its RMS is near 0.196/sqrt(12) = 0.057 rad/s or more.
  EXPECT_GT(difference.rms_error_rad_s, 0.04);
  EXPECT_LT(edges.rms_error_rad_s, difference.rms_error_rad_s / 5.0)
      << "edge timing " << edges.rms_error_rad_s << " vs difference " << difference.rms_error_rad_s;
  RecordProperty("rms_difference", std::to_string(difference.rms_error_rad_s));
  RecordProperty("rms_edge_timing", std::to_string(edges.rms_error_rad_s));
}

}  // namespace
