// The replay node, driven without DDS: from a recording made here, it
// publishes each sample as recorded, when its stamp is due at the rate asked
// (or in lockstep, each tick once the last was answered), and finishes
// after the last.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "ddsbot_mcap/writer.hpp"
#include "ddsbot_node/topics.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"
#include "node_test.hpp"
#include "ddsbot_node/recorded_topics.hpp"
#include "replay_node.hpp"
#include "scratch_dir.hpp"

namespace ddsbot::testing {
namespace {

using core::Side;

mcap::Bytes cdr(msg::WheelState state) {
  msg::WheelStatePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&state)());
  EXPECT_TRUE(type.serialize(&state, &payload));
  return mcap::Bytes(payload.data, payload.data + payload.length);
}

// Three left wheel states 10 ms apart, as the recorder writes them.
std::string recording(const std::string& dir) {
  mcap::BufferSink sink;
  mcap::Writer writer(sink, mcap::WriterOptions{});
  const auto idl = topics::schema_of("ddsbot::msg::WheelState");
  const auto schema =
      writer.add_schema("ddsbot::msg::WheelState", "omgidl", mcap::Bytes(idl.begin(), idl.end()));
  const auto channel = writer.add_channel(schema, topics::wheel_state(Side::left), "cdr");
  for (std::uint64_t seq = 0; seq < 3; ++seq) {
    const auto stamp = static_cast<std::int64_t>(seq) * 10 * kMs;
    writer.write({channel, static_cast<std::uint32_t>(seq), 1000 + seq,
                  static_cast<std::uint64_t>(stamp), cdr(wheel_state(seq, stamp, 7 * static_cast<std::int64_t>(seq)))});
  }
  writer.close();
  const std::string path = dir + "/recording.mcap";
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(sink.bytes.data()), static_cast<std::streamsize>(sink.bytes.size()));
  return path;
}

replay::ReplayParams params_for(const std::string& file, std::vector<std::string> topics) {
  replay::ReplayParams params;
  params.file = file;
  params.topics = std::move(topics);
  return params;
}

msg::OdometryEstimate estimate_at(std::int64_t stamp_ns) {
  msg::OdometryEstimate estimate;
  estimate.header().stamp_ns(stamp_ns);
  return estimate;
}

TEST(ReplayNode, PublishesEachSampleAsRecordedWhenItsStampIsDue) {
  const std::string file = recording(scratch_dir("replay_node"));
  TestBus bus;
  NodeIo io = test_io(bus, "replay");
  replay::ReplayParams params = params_for(file, {topics::wheel_state(Side::left)});
  params.rate = 2.0;
  replay::ReplayNode node(params, io);
  // At twice real time the samples stamped 0, 10 and 20 ms are due at 0, 5
  // and 10 ms after the start.
  EXPECT_EQ(node.start(at(0)).kind, Verdict::Kind::carry_on);
  EXPECT_EQ(bus.written<msg::WheelState>(topics::wheel_state(Side::left)).size(), 1u);
  ASSERT_TRUE(node.deadline().has_value());
  EXPECT_EQ(*node.deadline(), at(5 * kMs));
  EXPECT_EQ(node.react(at(4 * kMs)).kind, Verdict::Kind::carry_on);
  EXPECT_EQ(bus.written<msg::WheelState>(topics::wheel_state(Side::left)).size(), 1u);
  EXPECT_EQ(node.react(at(10 * kMs)).kind, Verdict::Kind::finished);
  const auto states = bus.written<msg::WheelState>(topics::wheel_state(Side::left));
  ASSERT_EQ(states.size(), 3u);
  for (std::uint64_t seq = 0; seq < 3; ++seq) {
    EXPECT_EQ(states[seq].header().seq(), seq);
    EXPECT_EQ(states[seq].header().stamp_ns(), static_cast<std::int64_t>(seq) * 10 * kMs);
    EXPECT_EQ(states[seq].counts(), 7 * static_cast<std::int64_t>(seq));
  }
}

TEST(ReplayNode, ATopicTheRecordingLacksIsRefused) {
  const std::string file = recording(scratch_dir("replay_node_lacks"));
  TestBus bus;
  NodeIo io = test_io(bus, "replay");
  EXPECT_THROW(replay::ReplayNode(params_for(file, {topics::kOdometry}), io), ConfigRefused);
}

// The left wheel's states in lockstep, each tick answered by an estimate.
replay::ReplayParams lockstep_params(const std::string& file) {
  replay::ReplayParams params = params_for(file, {topics::wheel_state(Side::left)});
  params.lockstep = true;
  params.answers = {topics::kOdometry};
  params.answer_timeout_s = 1.0;
  return params;
}

TEST(ReplayNode, InLockstepEachTickWaitsForTheAnswerToTheLast) {
  const std::string file = recording(scratch_dir("replay_node_lockstep"));
  TestBus bus;
  NodeIo io = test_io(bus, "replay");
  replay::ReplayNode node(lockstep_params(file), io);
  // The stamps of the states published so far, resends included (ms).
  const auto published = [&] {
    std::vector<std::int64_t> stamps;
    for (const auto& s : bus.written<msg::WheelState>(topics::wheel_state(Side::left))) {
      stamps.push_back(s.header().stamp_ns() / kMs);
    }
    return stamps;
  };
  using Stamps = std::vector<std::int64_t>;
  // The tick stamped 0 goes out at once; however late, the next waits for
  // an estimate stamped 0 or later. Unanswered, the tick goes out again
  // (the first after 5 ms, then every 20 ms: the plant's resend).
  EXPECT_EQ(node.start(at(0)).kind, Verdict::Kind::carry_on);
  EXPECT_EQ(published(), (Stamps{0}));
  EXPECT_EQ(*node.deadline(), at(5 * kMs));
  EXPECT_EQ(node.react(at(500 * kMs)).kind, Verdict::Kind::carry_on);
  EXPECT_EQ(published(), (Stamps{0, 0}));
  EXPECT_EQ(*node.deadline(), at(520 * kMs));
  bus.feed(topics::kOdometry, estimate_at(0));
  EXPECT_EQ(node.react(at(600 * kMs)).kind, Verdict::Kind::carry_on);
  EXPECT_EQ(published(), (Stamps{0, 0, 10}));  // the tick stamped 10 ms
  EXPECT_EQ(*node.deadline(), at(620 * kMs));
  // An answer to an older tick does not answer this one.
  bus.feed(topics::kOdometry, estimate_at(0));
  EXPECT_EQ(node.react(at(700 * kMs)).kind, Verdict::Kind::carry_on);
  EXPECT_EQ(published(), (Stamps{0, 0, 10, 10}));
  bus.feed(topics::kOdometry, estimate_at(10 * kMs));
  EXPECT_EQ(node.react(at(710 * kMs)).kind, Verdict::Kind::carry_on);
  EXPECT_EQ(published(), (Stamps{0, 0, 10, 10, 20}));
  bus.feed(topics::kOdometry, estimate_at(20 * kMs));
  EXPECT_EQ(node.react(at(715 * kMs)).kind, Verdict::Kind::finished);
  EXPECT_EQ(published().size(), 5u);
}

TEST(ReplayNode, InLockstepATickUnansweredForTheTimeoutFailsTheRunNamingTheTopic) {
  const std::string file = recording(scratch_dir("replay_node_lockstep_timeout"));
  TestBus bus;
  NodeIo io = test_io(bus, "replay");
  replay::ReplayNode node(lockstep_params(file), io);
  EXPECT_EQ(node.start(at(0)).kind, Verdict::Kind::carry_on);
  // Sent again at 990 ms; the next resend (1010 ms) is after the timeout.
  EXPECT_EQ(node.react(at(990 * kMs)).kind, Verdict::Kind::carry_on);
  ASSERT_TRUE(node.deadline().has_value());
  EXPECT_EQ(*node.deadline(), at(1000 * kMs));
  EXPECT_EQ(node.react(at(999 * kMs)).kind, Verdict::Kind::carry_on);
  const Verdict verdict = node.react(at(1000 * kMs));
  EXPECT_EQ(verdict.kind, Verdict::Kind::failed);
  EXPECT_NE(verdict.why.find(topics::kOdometry), std::string::npos);
}

}  // namespace
}  // namespace ddsbot::testing
