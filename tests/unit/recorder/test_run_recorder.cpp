// The recorder's table: one row per sample time, every topic joined on the
// state's stamp, references resolved as the controller resolves them, and
// sequence gaps counted.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "ddsbot_recording/columns.hpp"
#include "run_recorder.hpp"

namespace {

using ddsbot::core::BodyTwist;
using ddsbot::core::DiffDriveKinematics;
using ddsbot::core::Pose2D;
using ddsbot::core::ReferenceSource;
using ddsbot::core::Side;
using ddsbot::recorder::GapCounter;
using ddsbot::recorder::ReferenceSettings;
using ddsbot::recorder::RunRecorder;
using ddsbot::recorder::StateSample;
namespace column = ddsbot::recording::column;

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kTick = 10 * kMs;
// The run's first stamp is not 0 on hardware: t_s starts from it.
constexpr std::int64_t kStart = 5'000 * kMs;

RunRecorder make_recorder(ReferenceSource source = ReferenceSource::any) {
  return RunRecorder(ReferenceSettings{DiffDriveKinematics(0.035, 0.20), source, 0.5});
}

StateSample state(std::uint64_t seq, double velocity_rad_s = 0.0) {
  StateSample s;
  s.seq = seq;
  s.stamp_ns = kStart + static_cast<std::int64_t>(seq) * kTick;
  s.counts = static_cast<std::int64_t>(seq) * 10;
  s.position_rad = 0.1 * static_cast<double>(seq);
  s.velocity_rad_s = velocity_rad_s;
  s.applied_voltage_v = 0.5 * static_cast<double>(seq);
  return s;
}

std::int64_t stamp(std::uint64_t seq) { return kStart + static_cast<std::int64_t>(seq) * kTick; }

TEST(GapCounter, CountsSkippedNumbersAndRestarts) {
  GapCounter gaps;
  for (std::uint64_t seq : {3u, 4u, 7u, 8u, 0u, 1u}) gaps.on_seq(seq);
  // 3, 4, [5, 6 lost], 7, 8, then back to 0: a restart, not a gap.
  EXPECT_EQ(gaps.received, 6u);
  EXPECT_EQ(gaps.lost, 2u);
  EXPECT_EQ(gaps.restarts, 1u);
}

TEST(RunRecorder, JoinsEveryTopicOnTheStatesStamp) {
  RunRecorder r = make_recorder();
  for (std::uint64_t seq = 0; seq < 3; ++seq) {
    // Arrival order differs between topics; the rows do not.
    r.on_command(Side::right, stamp(seq), -1.0 * static_cast<double>(seq));
    r.on_state(Side::left, state(seq, 2.0));
    r.on_state(Side::right, state(seq, 3.0));
    r.on_command(Side::left, stamp(seq), 1.0 * static_cast<double>(seq));
    r.on_odometry(stamp(seq), Pose2D{0.01 * static_cast<double>(seq), 0.0, 0.0});
  }
  const auto table = r.table();
  ASSERT_EQ(table.rows(), 3u);
  EXPECT_EQ(table.at(column::kTime), (std::vector<double>{0.0, 0.01, 0.02}));
  EXPECT_EQ(table.at(column::kSeq), (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(table.at(column::wheel(Side::left, column::kVelocity)),
            (std::vector<double>{2.0, 2.0, 2.0}));
  EXPECT_EQ(table.at(column::wheel(Side::right, column::kCommand)),
            (std::vector<double>{0.0, -1.0, -2.0}));
  EXPECT_EQ(table.at(column::wheel(Side::left, column::kVoltage)),
            (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(table.at(column::wheel(Side::left, column::kCounts)), (std::vector<double>{0, 10, 20}));
  EXPECT_EQ(table.at(column::kOdomX), (std::vector<double>{0.0, 0.01, 0.02}));
  // No ground truth (hardware): NaN, not 0.
  for (double x : table.at(column::kTruthX)) EXPECT_TRUE(std::isnan(x));
  EXPECT_EQ(r.counts().rows_without_command, 0u);
}

TEST(RunRecorder, AMissingCommandIsNaNAndCounted) {
  RunRecorder r = make_recorder();
  r.on_state(Side::left, state(0));
  r.on_state(Side::right, state(0));
  r.on_command(Side::left, stamp(0), 1.0);
  const auto table = r.table();
  EXPECT_TRUE(std::isnan(table.at(column::wheel(Side::right, column::kCommand))[0]));
  EXPECT_EQ(r.counts().rows_without_command, 1u);
}

TEST(RunRecorder, GapsInEitherWheelAreLost) {
  RunRecorder r = make_recorder();
  for (std::uint64_t seq : {0u, 1u, 2u, 5u}) r.on_state(Side::left, state(seq));
  for (std::uint64_t seq : {0u, 1u, 2u, 3u, 4u, 5u}) r.on_state(Side::right, state(seq));
  EXPECT_EQ(r.counts().states_lost, 2u);  // left's 3 and 4
  EXPECT_EQ(r.counts().rows, 6u);         // the right wheel's rows are kept
  const auto table = r.table();
  EXPECT_TRUE(std::isnan(table.at(column::wheel(Side::left, column::kVelocity))[3]));
}

TEST(RunRecorder, TheSetpointIsTheNewestAtOrBeforeTheSampleUntilItTimesOut) {
  RunRecorder r = make_recorder();
  // Ticks 0..60; a wheel setpoint of 1 rad/s stamped at tick 1 and one of 2
  // rad/s at tick 3 (published a tick ahead, as the scenario does).
  r.on_wheel_setpoint(Side::left, stamp(1), 1.0);
  r.on_wheel_setpoint(Side::left, stamp(3), 2.0);
  for (std::uint64_t seq = 0; seq <= 60; ++seq) r.on_state(Side::left, state(seq));
  const auto setpoint = r.table().at(column::wheel(Side::left, column::kSetpoint));
  EXPECT_TRUE(std::isnan(setpoint[0]));  // none yet
  EXPECT_EQ(setpoint[1], 1.0);
  EXPECT_EQ(setpoint[2], 1.0);
  EXPECT_EQ(setpoint[3], 2.0);
  // The timeout is 0.5 s: at tick 53 the tick-3 setpoint is exactly 0.5 s
  // old and still in force; at tick 54 it is stale.
  EXPECT_EQ(setpoint[53], 2.0);
  EXPECT_TRUE(std::isnan(setpoint[54]));
}

TEST(RunRecorder, ABodyCommandBecomesEachWheelsSpeed) {
  RunRecorder r = make_recorder();
  // v = 0.035 m/s, omega = 0.35 rad/s on r = 0.035 m, b = 0.20 m:
  //   left  (v - omega*b/2)/r = (0.035 - 0.035)/0.035 = 0 rad/s
  //   right (v + omega*b/2)/r = (0.035 + 0.035)/0.035 = 2 rad/s
  r.on_body_command(stamp(0), BodyTwist{0.035, 0.35});
  r.on_state(Side::left, state(0));
  r.on_state(Side::right, state(0));
  const auto table = r.table();
  EXPECT_NEAR(table.at(column::wheel(Side::left, column::kSetpoint))[0], 0.0, 1e-12);
  EXPECT_NEAR(table.at(column::wheel(Side::right, column::kSetpoint))[0], 2.0, 1e-12);
}

TEST(RunRecorder, AnOpenLoopVoltageIsNoSpeedSetpoint) {
  RunRecorder r = make_recorder();
  r.on_wheel_voltage(Side::left, stamp(0), 3.0);
  r.on_state(Side::left, state(0));
  EXPECT_TRUE(std::isnan(r.table().at(column::wheel(Side::left, column::kSetpoint))[0]));
}

TEST(RunRecorder, TheSetpointSourceIsHonoured) {
  RunRecorder wheel_only = make_recorder(ReferenceSource::wheel);
  wheel_only.on_body_command(stamp(0), BodyTwist{0.035, 0.0});
  wheel_only.on_state(Side::left, state(0));
  EXPECT_TRUE(std::isnan(wheel_only.table().at(column::wheel(Side::left, column::kSetpoint))[0]));
}

}  // namespace
