// The replay node, driven without DDS: from a recording made here, it
// publishes each sample as recorded, when its stamp is due at the rate asked,
// and finishes after the last.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "ddsbot_mcap/writer.hpp"
#include "ddsbot_node/topics.hpp"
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

TEST(ReplayNode, PublishesEachSampleAsRecordedWhenItsStampIsDue) {
  const std::string file = recording(scratch_dir("replay_node"));
  TestBus bus;
  NodeIo io = test_io(bus, "replay");
  replay::ReplayNode node({file, {topics::wheel_state(Side::left)}, 2.0}, io);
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
  EXPECT_THROW(replay::ReplayNode({file, {topics::kOdometry}, 1.0}, io), ConfigRefused);
}

}  // namespace
}  // namespace ddsbot::testing
