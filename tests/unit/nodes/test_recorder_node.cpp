// The recorder node, driven without DDS: what it is given on its topics is
// what its MCAP holds, and so what the tables derived from it hold; a folder
// with another run's recording is refused; a run without a sample writes
// nothing.
#include <gtest/gtest.h>

#include <filesystem>

#include "ddsbot_node/sample_batcher.hpp"
#include "ddsbot_node/topics.hpp"
#include "msg/RecorderPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"
#include "ddsbot_recording_files/columns.hpp"
#include "ddsbot_recording_files/recording.hpp"
#include "node_test.hpp"
#include "recorder_node.hpp"
#include "recording_export.hpp"
#include "scratch_dir.hpp"

namespace ddsbot::testing {
namespace {

using core::Side;
namespace column = recording::column;

recorder::RecorderParams params_for(const std::string& dir, const std::string& run_id) {
  return recorder::RecorderParams{
      dir, {{core::DiffDriveKinematics(0.035, 0.20), core::ReferenceSource::any, 0.5}, 10 * kMs, true},
      "robot: {}\n", run_id, false, false, "simulated", std::nullopt};
}

// What both tests below feed, three ticks of both wheels, as the TSV has it.
void expect_three_ticks_in(const std::string& dir) {
  const recording::Recording tsv = recording::read_recording(dir + "/recording.tsv");
  ASSERT_EQ(tsv.rows(), 3u);
  EXPECT_EQ(tsv.at(column::kSeq), (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(tsv.at(column::kTime), (std::vector<double>{0.0, 0.01, 0.02}));
  EXPECT_EQ(tsv.at(column::wheel(Side::right, column::kCounts)), (std::vector<double>{0, 10, 20}));
  EXPECT_EQ(tsv.at(column::wheel(Side::left, column::kCommand)),
            (std::vector<double>{0.0, 0.5, 1.0}));
}

// Its progress, for a lockstep clock that must not run ahead of it.
void expect_progress_through(TestBus& bus, std::uint64_t seq) {
  const auto progress = bus.written<msg::RecorderProgress>(topics::kRecorderProgress);
  ASSERT_FALSE(progress.empty());
  EXPECT_EQ(progress.back().recorded_through(), seq);
}

TEST(RecorderNode, WritesWhatCameOnItsTopics) {
  const std::string dir = scratch_dir("recorder_node");
  TestBus bus;
  NodeIo io = test_io(bus, "recorder");
  recorder::RecorderNode node(params_for(dir, "run-1"), io);
  for (std::uint64_t seq = 0; seq < 3; ++seq) {
    const auto stamp = static_cast<std::int64_t>(seq) * 10 * kMs;
    for (Side side : core::kSides) {
      bus.feed(topics::wheel_state(side), wheel_state(seq, stamp, 10 * static_cast<std::int64_t>(seq)));
      bus.feed(topics::wheel_command(side), wheel_command(seq, stamp, 0.5 * static_cast<double>(seq)));
    }
  }
  // A lockstep re-send of tick 2: dropped as a duplicate.
  bus.feed(topics::wheel_state(Side::left), wheel_state(2, 20 * kMs, 20));
  node.react(at(0));
  expect_progress_through(bus, 2);
  node.finish();
  // 3 states and 3 commands of each wheel, and the re-sent state: 13 messages.
  const recorder::ExportedRun run = recorder::export_beside(dir + "/recording.mcap");
  EXPECT_TRUE(run.read.complete);
  EXPECT_EQ(run.read.messages, 13u);
  EXPECT_EQ(run.run_id, "run-1");
  EXPECT_EQ(run.config_yaml, "robot: {}\n");
  expect_three_ticks_in(dir);
  const std::string summary = read_text(dir + "/recording_summary.yaml");
  EXPECT_NE(summary.find("run_id: \"run-1\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("duplicates: 1 "), std::string::npos) << summary;
  EXPECT_NE(summary.find("states_lost: 0 "), std::string::npos) << summary;
  // Another run into the same folder is refused, as a bad config is (exit 2).
  TestBus other_bus;
  NodeIo other_io = test_io(other_bus, "recorder");
  EXPECT_THROW(recorder::RecorderNode(params_for(dir, "run-2"), other_io), ConfigRefused);
}

// In lockstep the same samples come in the services' batches: the
// recording is what it would have been sample by sample.
TEST(RecorderNode, WritesWhatCameInTheServicesBatchesAsIfOnItsTopics) {
  const std::string dir = scratch_dir("recorder_node_batches");
  TestBus bus;
  NodeIo io = test_io(bus, "recorder");
  recorder::RecorderParams params = params_for(dir, "run-1");
  params.batch_writers = 3;
  recorder::RecorderNode node(std::move(params), io);
  std::vector<msg::SampleBatch> batches;
  SampleBatcher plant([&](msg::SampleBatch& b) { batches.push_back(b); });
  SampleBatcher controllers([&](msg::SampleBatch& b) { batches.push_back(b); });
  for (std::uint64_t seq = 0; seq < 3; ++seq) {
    const auto stamp = static_cast<std::int64_t>(seq) * 10 * kMs;
    for (Side side : core::kSides) {
      msg::WheelState state = wheel_state(seq, stamp, 10 * static_cast<std::int64_t>(seq));
      plant.add<msg::WheelStatePubSubType>(topics::wheel_state(side), 1, state, 0);
      msg::WheelCommand command = wheel_command(seq, stamp, 0.5 * static_cast<double>(seq));
      controllers.add<msg::WheelCommandPubSubType>(topics::wheel_command(side), 2, command, 0);
    }
  }
  plant.flush();
  controllers.flush();
  ASSERT_EQ(batches.size(), 2u);
  for (const msg::SampleBatch& b : batches) bus.feed(topics::kRecorderBatch, b);
  // The same states on their own topic are not read: nothing is doubled.
  bus.feed(topics::wheel_state(Side::left), wheel_state(0, 0, 0));
  node.react(at(0));
  expect_progress_through(bus, 2);
  node.finish();
  // 3 states and 3 commands of each wheel: 12 messages.
  const recorder::ExportedRun run = recorder::export_beside(dir + "/recording.mcap");
  EXPECT_TRUE(run.read.complete);
  EXPECT_EQ(run.read.messages, 12u);
  expect_three_ticks_in(dir);
  const std::string summary = read_text(dir + "/recording_summary.yaml");
  EXPECT_NE(summary.find("duplicates: 0 "), std::string::npos) << summary;
  EXPECT_NE(summary.find("states_lost: 0 "), std::string::npos) << summary;
}

TEST(RecorderNode, AQuietRunWritesNothing) {
  const std::string dir = scratch_dir("recorder_node_quiet");
  TestBus bus;
  NodeIo io = test_io(bus, "recorder");
  recorder::RecorderNode node(params_for(dir, "run-1"), io);
  node.react(at(0));
  node.shutdown();
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace ddsbot::testing
