// RunSummary with the real config/sim.yaml: settle windows, their means,
// final poses paired by seq, and the printed table.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "ddsbot_config/config_loader.hpp"
#include "launch/run_summary.hpp"

namespace {

using ddsbot::core::Pose2D;
using ddsbot::core::Side;
using ddsbot::launcher::RunSummary;
using ddsbot::launcher::SettleWindow;

ddsbot::config::Config sim_config() {
  return ddsbot::config::load_config(DDSBOT_SOURCE_DIR "/config/sim.yaml");
}

constexpr std::int64_t kTickNs = 10'000'000;  // 10 ms

// sim.yaml segments: 1 hold [0,1) 0 | 2 step [1,4) 1 rad/s | 3 stop [4,5) |
// 4 straight [5,8) 0.03 m/s | 5 arc [8,11) 0.03 m/s, 0.3 rad/s | 6 spin [11,13) 0.5 rad/s |
// 7 stop [13,14). Windows: the last second of each (min(1, duration/2) = 1 s
// for all), kept only for moving segments that settle: 2, 4, 5, 6.
TEST(RunSummary, BuildsWindowsForMovingSettlingSegments) {
  const RunSummary summary(sim_config());
  const auto& w = summary.windows();
  ASSERT_EQ(w.size(), 4u);

  EXPECT_EQ(w[0].segment_number, 2);
  EXPECT_EQ(w[0].kind, "step");
  EXPECT_DOUBLE_EQ(w[0].segment_start_s, 1.0);
  EXPECT_DOUBLE_EQ(w[0].start_s, 3.0);
  EXPECT_DOUBLE_EQ(w[0].end_s, 4.0);
  EXPECT_DOUBLE_EQ(w[0].setpoint_rad_s[Side::left], 1.0);
  EXPECT_DOUBLE_EQ(w[0].setpoint_rad_s[Side::right], 1.0);

  // straight: 0.03/0.035 = 0.857142857 rad/s on both wheels.
  EXPECT_EQ(w[1].segment_number, 4);
  EXPECT_EQ(w[1].kind, "straight");
  EXPECT_DOUBLE_EQ(w[1].segment_start_s, 5.0);
  EXPECT_DOUBLE_EQ(w[1].start_s, 7.0);
  EXPECT_DOUBLE_EQ(w[1].end_s, 8.0);
  EXPECT_NEAR(w[1].setpoint_rad_s[Side::left], 0.857142857143, 1e-11);
  EXPECT_NEAR(w[1].setpoint_rad_s[Side::right], 0.857142857143, 1e-11);

  // arc: omega*b/2 = 0.3*0.1 = 0.03 m/s: left (0.03 - 0.03)/0.035 = 0,
  // right 0.06/0.035 = 1.714285714 rad/s.
  EXPECT_EQ(w[2].segment_number, 5);
  EXPECT_EQ(w[2].kind, "arc");
  EXPECT_DOUBLE_EQ(w[2].start_s, 10.0);
  EXPECT_DOUBLE_EQ(w[2].end_s, 11.0);
  EXPECT_NEAR(w[2].setpoint_rad_s[Side::left], 0.0, 1e-12);
  EXPECT_NEAR(w[2].setpoint_rad_s[Side::right], 1.714285714286, 1e-11);

  // spin: +/- 0.5*0.1/0.035 = +/- 1.428571429 rad/s, left backwards.
  EXPECT_EQ(w[3].segment_number, 6);
  EXPECT_EQ(w[3].kind, "spin");
  EXPECT_DOUBLE_EQ(w[3].segment_start_s, 11.0);
  EXPECT_DOUBLE_EQ(w[3].start_s, 12.0);
  EXPECT_DOUBLE_EQ(w[3].end_s, 13.0);
  EXPECT_NEAR(w[3].setpoint_rad_s[Side::left], -1.428571428571, 1e-11);
  EXPECT_NEAR(w[3].setpoint_rad_s[Side::right], 1.428571428571, 1e-11);

  for (const SettleWindow& window : w) {
    EXPECT_EQ(window.samples[Side::left], 0u);
    EXPECT_TRUE(std::isnan(window.mean_rad_s(Side::left)));  // no samples yet
  }
}

TEST(RunSummary, ShortSegmentWindowIsItsLastHalf) {
  ddsbot::config::Config config = sim_config();
  config.scenario.segments[1].duration_s = 1.5;  // step [1, 2.5): window [1.75, 2.5]
  const RunSummary summary(config);
  ASSERT_FALSE(summary.windows().empty());
  EXPECT_EQ(summary.windows()[0].kind, "step");
  EXPECT_DOUBLE_EQ(summary.windows()[0].start_s, 1.75);
  EXPECT_DOUBLE_EQ(summary.windows()[0].end_s, 2.5);
}

TEST(RunSummary, RampAndSquareGetNoWindow) {
  ddsbot::config::Config config = sim_config();
  config.scenario.segments[1].kind = ddsbot::core::SegmentKind::ramp;
  config.scenario.segments[1].from_rad_s = 0.0;
  config.scenario.segments[1].to_rad_s = 2.0;
  config.scenario.segments[0].kind = ddsbot::core::SegmentKind::square;
  const RunSummary summary(config);
  ASSERT_EQ(summary.windows().size(), 3u);  // straight, arc, spin remain
  EXPECT_EQ(summary.windows()[0].kind, "straight");
}

TEST(RunSummary, MeanCoversTheHalfOpenWindowOnly) {
  RunSummary summary(sim_config());
  // Samples every 10 ms from 2.50 s to 4.50 s. Left: the value is the stamp in
  // seconds; right: 100 outside (3, 4], 0.8 inside.
  for (std::int64_t k = 250; k <= 450; ++k) {
    const double t = static_cast<double>(k) * 0.01;
    summary.on_wheel_state(Side::left, k * kTickNs, t);
    summary.on_wheel_state(Side::right, k * kTickNs, (k > 300 && k <= 400) ? 0.8 : 100.0);
  }
  const SettleWindow& step = summary.windows()[0];
  // (3.00, 4.00]: k = 301..400, 100 samples; the stamp-3.00 sample covers
  // (2.99, 3.00] and is outside, the stamp-4.00 one is inside.
  EXPECT_EQ(step.samples[Side::left], 100u);
  EXPECT_EQ(step.samples[Side::right], 100u);
  // Mean of 0.01*k for k = 301..400: 0.01*(301 + 400)/2 = 3.505.
  EXPECT_NEAR(step.mean_rad_s(Side::left), 3.505, 1e-12);
  EXPECT_NEAR(step.mean_rad_s(Side::right), 0.8, 1e-12);
  // The other windows saw nothing.
  for (std::size_t i = 1; i < summary.windows().size(); ++i) {
    EXPECT_EQ(summary.windows()[i].samples[Side::left], 0u);
    EXPECT_EQ(summary.windows()[i].samples[Side::right], 0u);
  }
}

TEST(RunSummary, UnevenSamplesCountForTheTimeTheyCover) {
  // A firmware that skips deadlines: in (3, 4] samples 1 ms and 2 ms apart
  // alternately, from 3.000 s: 3.001, 3.003, 3.004, 3.006, ... A wheel
  // turning 1 rad/s through 1 mrad steps shows 1 rad/s over 1 ms and also
  // over 2 ms; here, as a quantized quotient would, 0 over 1 ms and 1.5 over
  // 2 ms. Per 3 ms: (0*1 + 1.5*2)/3 = 1.0 rad/s; a plain mean would be 0.75.
  RunSummary summary(sim_config());
  std::int64_t t_us = 3'000'000;
  summary.on_wheel_state(Side::left, t_us * 1000, 0.0);
  for (int i = 0; t_us < 3'999'000; ++i) {
    const bool short_gap = i % 2 == 0;
    t_us += short_gap ? 1000 : 2000;
    summary.on_wheel_state(Side::left, t_us * 1000, short_gap ? 0.0 : 1.5);
  }
  // The last sample is at 3.999 s, after 333 pairs: 999 ms covered, of which
  // 333 * 2 ms at 1.5 rad/s, 0.999 rad: 0.999 rad / 0.999 s = 1.0 rad/s.
  EXPECT_EQ(t_us, 3'999'000);
  EXPECT_EQ(summary.windows()[0].samples[Side::left], 666u);
  EXPECT_NEAR(summary.windows()[0].mean_rad_s(Side::left), 1.0, 1e-9);
}

TEST(RunSummary, FinalPosesPairOdometryAndTruthBySeq) {
  RunSummary summary(sim_config());
  EXPECT_FALSE(summary.final_poses().has_value());
  summary.on_odometry(1, Pose2D{1.0, 0.0, 0.0});
  summary.on_odometry(2, Pose2D{2.0, 0.0, 0.0});
  summary.on_odometry(3, Pose2D{3.0, 0.0, 0.0});
  EXPECT_FALSE(summary.final_poses().has_value());  // no truth yet
  summary.on_ground_truth(2, Pose2D{2.5, 0.1, 0.2});
  summary.on_ground_truth(1, Pose2D{1.5, 0.0, 0.0});
  auto poses = summary.final_poses();
  ASSERT_TRUE(poses.has_value());
  // Newest odometry seq with a truth of the same seq: 2, not 3.
  EXPECT_DOUBLE_EQ(poses->first.x_m, 2.0);
  EXPECT_DOUBLE_EQ(poses->second.x_m, 2.5);
  EXPECT_DOUBLE_EQ(poses->second.phi_rad, 0.2);
  summary.on_ground_truth(4, Pose2D{4.5, 0.0, 0.0});  // no odometry 4
  summary.on_ground_truth(3, Pose2D{3.5, 0.0, 0.0});
  poses = summary.final_poses();
  ASSERT_TRUE(poses.has_value());
  EXPECT_DOUBLE_EQ(poses->first.x_m, 3.0);
  EXPECT_DOUBLE_EQ(poses->second.x_m, 3.5);
}

TEST(RunSummary, PFractionIsKKpOverOnePlusKKp) {
  const RunSummary summary(sim_config());
  // K = 2.2, Kp = 2: 4.4/5.4 = 0.814814814815 on both wheels.
  EXPECT_NEAR(summary.p_fraction(Side::left), 0.814814814815, 1e-12);
  EXPECT_NEAR(summary.p_fraction(Side::right), 0.814814814815, 1e-12);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(RunSummary, FormatHasTheKeyLines) {
  RunSummary summary(sim_config());
  // Step window: 0.75 on the left, 0.8 on the right.
  for (std::int64_t k = 301; k <= 400; ++k) {
    summary.on_wheel_state(Side::left, k * kTickNs, 0.75);
    summary.on_wheel_state(Side::right, k * kTickNs, 0.8);
  }
  summary.on_odometry(7, Pose2D{1.0, 2.0, 0.5});
  summary.on_ground_truth(7, Pose2D{1.003, 2.004, 0.501});
  summary.set_timing(14.0, 7.0);
  summary.set_ready_after_s(0.25);
  summary.set_memory({{"plant", 10240, 9216, 20480}});
  summary.set_restarts({{"odometry", 3.25, "killed by signal 9 (Killed)"}});
  const std::string text = summary.format();
  SCOPED_TRACE(text);

  EXPECT_TRUE(contains(text, "== ddsbot run summary =="));
  // "%-14s %-13s %-6s %10.3f %12.3f %12.3f": setpoint 1, mean 0.75, P theory 0.815*1.
  EXPECT_TRUE(
      contains(text, "2 step         3.00-4.00     left        1.000        0.750        0.815\n"));
  EXPECT_TRUE(
      contains(text, "                             right       1.000        0.800        0.815\n"));
  EXPECT_FALSE(contains(text, "straight"));  // a window without samples is not printed
  EXPECT_TRUE(contains(
      text, "P theory: K*Kp/(1+K*Kp)*setpoint = 0.8148*setpoint (left), 0.8148 (right)\n"));
  EXPECT_FALSE(contains(text, "P theory*"));
  // Pose error: hypot(3, 4) mm = 5.00 mm, heading (0.5 - 0.501) rad = -1.000 mrad.
  EXPECT_TRUE(contains(text, "position error 5.00 mm, heading error -1.000 mrad"));
  // 14/7 = 2.
  EXPECT_TRUE(contains(text, "sim time 14.00 s, wall time 7.00 s, sim/wall 2.00"));
  EXPECT_TRUE(contains(text, "all services ready 250 ms after launch"));
  // 9216 KiB = 9.0 MiB at a tenth of the run, 10240 KiB = 10.0 MiB at the end,
  // 20480 KiB = 20.0 MiB peak ("%-18s %14.1f %14.1f %12.1f").
  EXPECT_TRUE(contains(text, "plant                         9.0           10.0         20.0\n"));
  // Every restart, when and after what.
  EXPECT_TRUE(contains(text, "odometry                 3.25  killed by signal 9 (Killed)\n"));
  EXPECT_TRUE(summary.non_finite().empty());
  EXPECT_FALSE(contains(text, "NOT FINITE"));
}

TEST(RunSummary, NonFiniteValuesAreFlagged) {
  RunSummary summary(sim_config());
  summary.on_wheel_state(Side::left, 350 * kTickNs, std::nan(""));
  summary.on_odometry(7, Pose2D{1.0, 2.0, 0.5});
  summary.on_ground_truth(7, Pose2D{std::nan(""), 2.0, 0.5});
  EXPECT_EQ(summary.non_finite(),
            (std::vector<std::string>{"segment 2 left mean speed", "ground-truth pose"}));
  const std::string text = summary.format();
  EXPECT_TRUE(contains(text, "NOT FINITE: segment 2 left mean speed (NaN or infinite)")) << text;
  EXPECT_TRUE(contains(text, "NOT FINITE: ground-truth pose")) << text;
}

TEST(RunSummary, FormatWithoutPosesOrTimingSaysSo) {
  ddsbot::config::Config config = sim_config();
  config.controller.ki_v_per_rad = 1.0;  // not a pure P loop: theory marked with *
  const RunSummary summary(config);
  const std::string text = summary.format();
  SCOPED_TRACE(text);
  EXPECT_TRUE(contains(text, "no odometry and ground truth of the same tick were received"));
  EXPECT_TRUE(contains(text, "sim/wall 0.00"));  // wall 0: no division by zero
  EXPECT_TRUE(contains(text, "P theory*"));
  EXPECT_TRUE(contains(text, "so it does not apply"));
  EXPECT_FALSE(contains(text, "all services ready"));
}

}  // namespace
