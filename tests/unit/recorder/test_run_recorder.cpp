// The recorder's table: one row per sample time, every topic joined on the
// state's stamp, references resolved as the controller resolves them, and
// sequence gaps counted.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "ddsbot_recording_files/columns.hpp"
#include "run_recorder.hpp"

namespace {

using ddsbot::core::BodyTwist;
using ddsbot::core::DiffDriveKinematics;
using ddsbot::core::Pose2D;
using ddsbot::core::ReferenceSource;
using ddsbot::core::Side;
using ddsbot::recorder::RecorderSettings;
using ddsbot::recorder::ReferenceSettings;
using ddsbot::recorder::RunRecorder;
using ddsbot::recorder::SequenceTracker;
using ddsbot::recorder::StateSample;
using Arrival = SequenceTracker::Arrival;
namespace column = ddsbot::recording::column;

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kTick = 10 * kMs;
// The run's first stamp is not 0 on hardware (the firmware's clock): t_s is
// the run's time, seq k at k periods, whatever the stamps' origin.
constexpr std::int64_t kStart = 5'000 * kMs;

RunRecorder make_recorder(ReferenceSource source = ReferenceSource::any,
                          bool from_the_first_tick = true) {
  return RunRecorder(RecorderSettings{
      ReferenceSettings{DiffDriveKinematics(0.035, 0.20), source, 0.5}, kTick,
      from_the_first_tick});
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

TEST(SequenceTracker, CountsSkippedNumbersAsLost) {
  SequenceTracker seq;
  std::vector<Arrival> arrivals;
  for (std::uint64_t n : {3u, 4u, 7u, 8u}) arrivals.push_back(seq.on_seq(n, 1));
  // 3, 4, [5, 6 lost], 7, 8
  EXPECT_EQ(arrivals, (std::vector<Arrival>{Arrival::next, Arrival::next, Arrival::gap,
                                            Arrival::next}));
  EXPECT_EQ(seq.received(), 4u);
  EXPECT_EQ(seq.lost(), 2u);
  EXPECT_EQ(seq.gap_from(), 5u);
  EXPECT_EQ(seq.gap_to(), 6u);
  EXPECT_EQ(seq.first(), 3u);
  EXPECT_EQ(seq.last(), 8u);
}

TEST(SequenceTracker, ARepeatedSampleIsADuplicateNotARestart) {
  // A lockstep re-send repeats the unanswered tick's seq: 14 re-sends were
  // once counted as 14 board resets ("source restarted").
  SequenceTracker seq;
  seq.on_seq(0, 1);
  for (std::uint64_t tick = 1; tick <= 14; ++tick) {
    EXPECT_EQ(seq.on_seq(tick, 1), Arrival::next);
    EXPECT_EQ(seq.on_seq(tick, 1), Arrival::duplicate);  // re-sent
  }
  // A writer's history replayed after rediscovery: older numbers, same writer.
  EXPECT_EQ(seq.on_seq(10, 1), Arrival::duplicate);
  EXPECT_EQ(seq.duplicates(), 15u);
  EXPECT_EQ(seq.writer_restarts(), 0u);
  EXPECT_EQ(seq.lost(), 0u);
  EXPECT_EQ(seq.received(), 15u);
}

TEST(SequenceTracker, AnotherWriterNumberingFromLowerDownIsARestart) {
  SequenceTracker seq;
  for (std::uint64_t n = 0; n < 5; ++n) seq.on_seq(n, 1);
  // A restarted plant: a new writer, from 0 again.
  EXPECT_EQ(seq.on_seq(0, 2), Arrival::writer_restart);
  EXPECT_EQ(seq.on_seq(1, 2), Arrival::next);
  // A restarted gateway goes on with the run's numbers: no restart then.
  EXPECT_EQ(seq.on_seq(2, 3), Arrival::next);
  EXPECT_EQ(seq.writer_restarts(), 1u);
  EXPECT_EQ(seq.duplicates(), 0u);
  EXPECT_EQ(seq.lost(), 0u);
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

TEST(RunRecorder, DuplicatesAreDroppedAndCountedNotRecordedTwice) {
  RunRecorder r = make_recorder();
  for (std::uint64_t seq = 0; seq < 3; ++seq) {
    for (int copy = 0; copy < 2; ++copy) {
      r.on_state(Side::left, state(seq));
      r.on_state(Side::right, state(seq));
    }
  }
  const auto c = r.counts();
  EXPECT_EQ(c.rows, 3u);
  EXPECT_EQ(c.duplicates, 6u);
  EXPECT_EQ(c.writer_restarts, 0u);
  EXPECT_EQ(c.states_lost, 0u);
}

TEST(RunRecorder, TheTableHoldsTheRunsWindowOnly) {
  // On the simulated Uno the ground truth goes on after the gateway's last
  // state: 28 rows of truth only once ended a 4 s recording. Rows before the
  // first state or after the last are not the run's.
  RunRecorder r = make_recorder();
  r.on_truth(stamp(0) - kTick, Pose2D{9.0, 9.0, 9.0});
  for (std::uint64_t seq = 0; seq < 5; ++seq) {
    r.on_state(Side::left, state(seq));
    r.on_state(Side::right, state(seq));
    r.on_truth(stamp(seq), Pose2D{0.1 * static_cast<double>(seq), 0.0, 0.0});
  }
  for (std::uint64_t seq = 5; seq < 33; ++seq) r.on_truth(stamp(seq), Pose2D{1.0, 0.0, 0.0});
  const auto table = r.table();
  ASSERT_EQ(table.rows(), 5u);
  EXPECT_EQ(r.counts().rows, 5u);
  EXPECT_EQ(table.at(column::kTruthX).back(), 0.4);
  EXPECT_EQ(table.at(column::kTime).back(), 0.04);
  // A lost state inside the window stays a row (its truth is the run's).
  RunRecorder gap = make_recorder();
  for (std::uint64_t seq : {0u, 1u, 3u}) {
    gap.on_state(Side::left, state(seq));
    gap.on_state(Side::right, state(seq));
  }
  gap.on_truth(stamp(2), Pose2D{0.2, 0.0, 0.0});
  EXPECT_EQ(gap.table().rows(), 4u);
  EXPECT_EQ(gap.counts().states_lost, 2u);  // seq 2 of both wheels
}

TEST(RunRecorder, ARestartedRecorderCountsWhatItMissedAsLostAndKeepsTheRunsTime) {
  // Part of the graph, it was there from tick 0: started again, it hears
  // seq 2669 first. Those 2669 ticks of both wheels are lost (it once said
  // "0 lost"), and t_s is the run's time, not 0 again.
  RunRecorder r = make_recorder();
  for (std::uint64_t seq = 2669; seq < 2672; ++seq) {
    r.on_state(Side::left, state(seq));
    r.on_state(Side::right, state(seq));
  }
  EXPECT_EQ(r.counts().states_lost, 2u * 2669u);
  EXPECT_EQ(r.counts().first_seq, 2669u);
  const auto t = r.table().at(column::kTime);
  EXPECT_NEAR(t.front(), 26.69, 1e-9);  // 2669 ticks of 10 ms
  EXPECT_NEAR(t.back(), 26.71, 1e-9);
}

TEST(RunRecorder, ARecorderJoiningARunningGraphStartsWhereItJoins) {
  // `ddsbot record` joins when it is started: what came before is not lost.
  RunRecorder r = make_recorder(ReferenceSource::any, false);
  for (std::uint64_t seq = 500; seq < 503; ++seq) {
    r.on_state(Side::left, state(seq));
    r.on_state(Side::right, state(seq));
  }
  EXPECT_EQ(r.counts().states_lost, 0u);
  EXPECT_NEAR(r.table().at(column::kTime).front(), 5.0, 1e-9);
}

TEST(RunRecorder, RecordedThroughIsWhereBothWheelsAre) {
  RunRecorder r = make_recorder();
  EXPECT_FALSE(r.recorded_through().has_value());
  for (std::uint64_t seq = 0; seq < 10; ++seq) r.on_state(Side::left, state(seq));
  EXPECT_FALSE(r.recorded_through().has_value());
  for (std::uint64_t seq = 0; seq < 7; ++seq) r.on_state(Side::right, state(seq));
  EXPECT_EQ(r.recorded_through(), 6u);
}

}  // namespace
