// The recorder's and the bridge's batches (SampleBatcher, ThinnedBatcher,
// TopicTap's batch side): what goes in comes out as its own topic carried
// it, a batch goes when full or old, a live view's copies are thinned to its
// rate, and a tap hands each batched sample on as if its topic had brought
// it.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <vector>

#include "ddsbot_node/node_io.hpp"
#include "ddsbot_node/sample_batcher.hpp"
#include "ddsbot_node/test_bus.hpp"
#include "ddsbot_node/topic_tap.hpp"
#include "ddsbot_node/topics.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/RecorderPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"

namespace {

using namespace ddsbot;
using Clock = SampleBatcher::Clock;

msg::WheelState state_at(std::uint64_t seq) {
  msg::WheelState s;
  s.header().seq(seq);
  s.header().stamp_ns(static_cast<std::int64_t>(seq) * 10'000'000);
  s.counts(-3);
  s.edges(7);
  return s;
}

std::uint64_t le64(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(b[at + i]) << (8 * i);
  return v;
}

TEST(SampleBatcher, ASampleIsBatchedAsItsTopicCarriedIt) {
  std::vector<msg::SampleBatch> sent;
  SampleBatcher batcher([&](msg::SampleBatch& b) { sent.push_back(b); });
  msg::WheelState state = state_at(42);
  batcher.add<msg::WheelStatePubSubType>("ddsbot/wheel/left/state", 99, state, 123);
  batcher.flush();
  ASSERT_EQ(sent.size(), 1u);
  ASSERT_EQ(sent[0].samples().size(), 1u);
  const msg::BatchedSample& s = sent[0].samples()[0];
  EXPECT_EQ(std::string(s.topic().c_str()), "ddsbot/wheel/left/state");
  EXPECT_EQ(s.writer(), 99u);
  EXPECT_EQ(s.seq(), 42u);
  EXPECT_EQ(s.stamp_ns(), 420'000'000);
  EXPECT_EQ(s.written_ns(), 123);
  // Plain CDR, little endian: the encapsulation header 00 01 00 00, then
  // seq, stamp, counts and five more 8-byte fields (8 x 8 = 64 bytes from
  // offset 4), then `edges` (4 bytes at 68): 72 bytes.
  const std::vector<std::uint8_t>& cdr = s.cdr();
  ASSERT_EQ(cdr.size(), 72u);
  EXPECT_EQ(std::vector<std::uint8_t>(cdr.begin(), cdr.begin() + 4),
            (std::vector<std::uint8_t>{0x00, 0x01, 0x00, 0x00}));
  EXPECT_EQ(le64(cdr, 4), 42u);
  EXPECT_EQ(le64(cdr, 12), 420'000'000u);
  EXPECT_EQ(static_cast<std::int64_t>(le64(cdr, 20)), -3);
  EXPECT_EQ(cdr[68], 7);
  // And the type's own deserializer reads the sample back.
  msg::WheelStatePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(cdr.size()));
  std::memcpy(payload.data, cdr.data(), cdr.size());
  payload.length = static_cast<std::uint32_t>(cdr.size());
  msg::WheelState back;
  ASSERT_TRUE(type.deserialize(&payload, &back));
  EXPECT_EQ(back, state);
}

TEST(SampleBatcher, ABatchGoesWhenItHolds256Samples) {
  std::vector<msg::SampleBatch> sent;
  SampleBatcher batcher([&](msg::SampleBatch& b) { sent.push_back(b); });
  const Clock::time_point t0{};
  for (std::uint64_t i = 0; i < 257; ++i) {
    msg::WheelState s = state_at(i);
    batcher.add<msg::WheelStatePubSubType>("ddsbot/wheel/left/state", 1, s, 0, t0);
  }
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].samples().size(), 256u);
  EXPECT_EQ(sent[0].header().seq(), 0u);
  EXPECT_EQ(sent[0].header().stamp_ns(), 2'550'000'000);  // its last sample's: 255 x 10 ms
  EXPECT_EQ(batcher.pending(), 1u);
  batcher.flush();
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(sent[1].header().seq(), 1u);
  EXPECT_EQ(sent[1].samples()[0].seq(), 256u);
  batcher.flush();  // nothing pending: nothing sent
  EXPECT_EQ(sent.size(), 2u);
}

TEST(SampleBatcher, ABatchGoesWhenItsOldestSampleIs200MsOld) {
  std::vector<msg::SampleBatch> sent;
  SampleBatcher batcher([&](msg::SampleBatch& b) { sent.push_back(b); });
  const Clock::time_point t0 = Clock::time_point{} + std::chrono::seconds(5);
  EXPECT_FALSE(batcher.due());
  msg::WheelState s = state_at(0);
  batcher.add<msg::WheelStatePubSubType>("t", 1, s, 0, t0);
  ASSERT_TRUE(batcher.due());
  EXPECT_EQ(*batcher.due(), t0 + std::chrono::milliseconds(200));
  batcher.add<msg::WheelStatePubSubType>("t", 1, s, 0, t0 + std::chrono::milliseconds(199));
  batcher.flush_if_due(t0 + std::chrono::milliseconds(199));
  EXPECT_TRUE(sent.empty());
  // The third sample, 200 ms after the first, sends all three.
  batcher.add<msg::WheelStatePubSubType>("t", 1, s, 0, t0 + std::chrono::milliseconds(200));
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].samples().size(), 3u);
  // An idle service's lifecycle sends one that waited long enough.
  batcher.add<msg::WheelStatePubSubType>("t", 1, s, 0, t0 + std::chrono::seconds(1));
  batcher.flush_if_due(t0 + std::chrono::milliseconds(1199));
  EXPECT_EQ(sent.size(), 1u);
  batcher.flush_if_due(t0 + std::chrono::milliseconds(1200));
  EXPECT_EQ(sent.size(), 2u);
}

TEST(SampleBatcher, ALiveBatchGoesWhenItsOldestSampleIs50MsOld) {
  std::vector<msg::SampleBatch> sent;
  SampleBatcher batcher([&](msg::SampleBatch& b) { sent.push_back(b); }, SampleBatcher::kLiveMaxAge);
  const Clock::time_point t0 = Clock::time_point{} + std::chrono::seconds(5);
  msg::WheelState s = state_at(0);
  batcher.add<msg::WheelStatePubSubType>("t", 1, s, 0, t0);
  ASSERT_TRUE(batcher.due());
  EXPECT_EQ(*batcher.due(), t0 + std::chrono::milliseconds(50));
  batcher.add<msg::WheelStatePubSubType>("t", 1, s, 0, t0 + std::chrono::milliseconds(49));
  EXPECT_TRUE(sent.empty());
  batcher.add<msg::WheelStatePubSubType>("t", 1, s, 0, t0 + std::chrono::milliseconds(50));
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].samples().size(), 3u);
}

// A writer's copies into the live batches: RateLimiter::for_stream(200 Hz)
// holds 200 x 0.1 = 20 tokens and earns one each 5 ms.
TEST(ThinnedBatcher, ALockstepPaceIsThinnedToTheRateAndItsBurst) {
  std::vector<msg::SampleBatch> sent;
  auto batcher = std::make_shared<SampleBatcher>([&](msg::SampleBatch& b) { sent.push_back(b); });
  ThinnedBatcher live(batcher, 200.0);
  const Clock::time_point t0 = Clock::time_point{} + std::chrono::seconds(5);
  // 1000 ticks 7 us apart (a lockstep run far faster than real time), over
  // 6.993 ms. Each tick earns 7 us x 200/s = 0.0014 tokens. Ticks 0-19
  // spend the burst: 20 - 20 + 19 x 0.0014 = 0.0266 left. The next token is
  // whole after 0.9734 / 0.0014 = 695.3 more ticks: at tick 19 + 696 = 715
  // (0.0266 + 696 x 0.0014 = 1.001). Another would need 715 ticks more,
  // past the last: 21 in all.
  int added = 0;
  for (int i = 0; i < 1000; ++i) {
    msg::WheelState s = state_at(static_cast<std::uint64_t>(i));
    const Clock::time_point at = t0 + std::chrono::microseconds(7 * i);
    added += live.add<msg::WheelStatePubSubType>("t", 1, s, 0, at) ? 1 : 0;
  }
  EXPECT_EQ(added, 21);
  batcher->flush();
  ASSERT_EQ(sent.size(), 1u);
  ASSERT_EQ(sent[0].samples().size(), 21u);
  // The burst is the first 20 ticks; the 21st is tick 715.
  EXPECT_EQ(sent[0].samples()[19].seq(), 19u);
  EXPECT_EQ(sent[0].samples()[20].seq(), 715u);
}

TEST(ThinnedBatcher, ARealTimeStreamBelowTheRatePassesWholeAndZeroMeansEverySample) {
  auto batcher = std::make_shared<SampleBatcher>([](msg::SampleBatch&) {});
  ThinnedBatcher live(batcher, 200.0);
  ThinnedBatcher every(batcher, 0.0);
  const Clock::time_point t0 = Clock::time_point{} + std::chrono::seconds(5);
  int live_added = 0;
  int every_added = 0;
  // 100 Hz for 2 s: a token spent each 10 ms, two earned.
  for (int i = 0; i < 200; ++i) {
    msg::WheelState s = state_at(static_cast<std::uint64_t>(i));
    const Clock::time_point at = t0 + std::chrono::milliseconds(10 * i);
    live_added += live.add<msg::WheelStatePubSubType>("t", 1, s, 0, at) ? 1 : 0;
    // And 100 more at the same instant for the unlimited one.
    for (int j = 0; j < 100; ++j) {
      every_added += every.add<msg::WheelStatePubSubType>("t", 1, s, 0, at) ? 1 : 0;
    }
  }
  EXPECT_EQ(live_added, 200);
  EXPECT_EQ(every_added, 200 * 100);
}

TEST(SampleBatcher, WhatDoesNotFitABatchedSampleIsRefused) {
  SampleBatcher batcher([](msg::SampleBatch&) {});
  // The IDL's bounds, idl/Recorder.idl: string<48> topic, sequence<octet, 128> cdr.
  const std::vector<std::uint8_t> bytes(129, 0);
  EXPECT_THROW(batcher.add_bytes("t", 1, 0, 0, 0, bytes.data(), 129), std::logic_error);
  EXPECT_THROW(batcher.add_bytes(std::string(49, 'x'), 1, 0, 0, 0, bytes.data(), 1),
               std::logic_error);
  EXPECT_EQ(batcher.pending(), 0u);
  batcher.add_bytes(std::string(48, 'x'), 1, 0, 0, 0, bytes.data(), 128);
  EXPECT_EQ(batcher.pending(), 1u);
}

TEST(SampleBatcher, EveryBatchedTypeFitsAndAFullBatchIsOneDatagram) {
  // Each per-tick type's largest serialization (its encapsulation's 4 bytes
  // included) fits a BatchedSample's bytes, so a run never meets the refusal above.
  EXPECT_LE(msg::WheelStatePubSubType().m_typeSize, SampleBatcher::kCdrBound);
  EXPECT_LE(msg::WheelCommandPubSubType().m_typeSize, SampleBatcher::kCdrBound);
  EXPECT_LE(msg::WheelSetpointPubSubType().m_typeSize, SampleBatcher::kCdrBound);
  EXPECT_LE(msg::BodyCommandPubSubType().m_typeSize, SampleBatcher::kCdrBound);
  EXPECT_LE(msg::OdometryEstimatePubSubType().m_typeSize, SampleBatcher::kCdrBound);
  EXPECT_LE(msg::Pose2DPubSubType().m_typeSize, SampleBatcher::kCdrBound);
  // A batch of 256 entries of the largest kind: 256 x (4 + 49 + 3 padding +
  // 4 x 8 + 4 + 128) = 256 x 220 = 56 320 bytes, plus the header and the
  // sequence's length; within a UDP datagram of 65 500 with room for RTPS's
  // headers (a few hundred bytes), so a batch never goes in fragments.
  const std::size_t max_batch = msg::SampleBatch::getMaxCdrSerializedSize();
  EXPECT_GE(max_batch, 256u * 220u);
  EXPECT_LE(max_batch, 65'500u - 1'000u);
}

TEST(TopicTapBatches, ABatchedSampleIsTappedAsItsOwnTopicsAndTheTopicIsNotReadAlone) {
  TestBus bus;
  NodeIo io(bus, ServiceContext{});
  const std::vector<topics::RecordedTopic> recorded = topics::recorded_topics();
  TopicTap tap(io, recorded, nullptr, ddsbot::dds::Channel::stream,
               FromBatches{topics::kRecorderBatch, 4});
  std::size_t state_index = recorded.size();
  for (std::size_t i = 0; i < recorded.size(); ++i) {
    if (recorded[i].topic == topics::wheel_state(core::Side::right)) state_index = i;
  }
  ASSERT_LT(state_index, recorded.size());
  // A batch with a wheel state and a topic no recording has.
  std::vector<msg::SampleBatch> sent;
  SampleBatcher batcher([&](msg::SampleBatch& b) { sent.push_back(b); });
  msg::WheelState state = state_at(5);
  batcher.add<msg::WheelStatePubSubType>(topics::wheel_state(core::Side::right), 77, state, 9);
  batcher.add<msg::WheelStatePubSubType>("ddsbot/no/such/topic", 77, state, 9);
  batcher.flush();
  ASSERT_EQ(sent.size(), 1u);
  bus.feed(topics::kRecorderBatch, sent[0]);
  // The same state on its own topic: a lockstep recorder does not read it there.
  bus.feed(topics::wheel_state(core::Side::right), state);
  std::vector<TappedSample> got;
  std::vector<std::vector<std::uint8_t>> bytes;
  EXPECT_EQ(tap.drain([&](const TappedSample& s) {
    got.push_back(s);
    bytes.push_back(*s.cdr);
  }),
            1u);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].topic, state_index);
  EXPECT_EQ(got[0].seq, 5u);
  EXPECT_EQ(got[0].stamp_ns, 50'000'000);
  EXPECT_EQ(got[0].writer, 77u);
  EXPECT_EQ(got[0].written_ns, 9);
  EXPECT_EQ(bytes[0], sent[0].samples()[0].cdr());
}

TEST(TopicTapBatches, ABridgeTapsTheLiveBatchesAndNotTheRecorders) {
  TestBus bus;
  NodeIo io(bus, ServiceContext{});
  TopicTap tap(io, topics::recorded_topics(), nullptr, ddsbot::dds::Channel::latest,
               FromBatches{topics::kLiveBatch, 0});
  std::vector<msg::SampleBatch> sent;
  SampleBatcher batcher([&](msg::SampleBatch& b) { sent.push_back(b); });
  msg::WheelState state = state_at(8);
  batcher.add<msg::WheelStatePubSubType>(topics::wheel_state(core::Side::left), 3, state, 9);
  batcher.flush();
  ASSERT_EQ(sent.size(), 1u);
  bus.feed(topics::kRecorderBatch, sent[0]);
  std::vector<std::uint64_t> seqs;
  EXPECT_EQ(tap.drain([&](const TappedSample& s) { seqs.push_back(s.seq); }), 0u);
  bus.feed(topics::kLiveBatch, sent[0]);
  EXPECT_EQ(tap.drain([&](const TappedSample& s) { seqs.push_back(s.seq); }), 1u);
  EXPECT_EQ(seqs, std::vector<std::uint64_t>{8});
}

TEST(NodeIoBatches, EachKindOfBatchIsDeclaredOnceAsAWrite) {
  TestBus bus;
  NodeIo io(bus, ServiceContext{});
  io.batch_for_live_view(200.0);
  io.batch_for_live_view(200.0);
  io.batch_for_recorder();
  EXPECT_TRUE(io.live_batches());
  EXPECT_TRUE(io.graph_batches());
  EXPECT_EQ(io.writes(), (std::vector<std::string>{topics::kLiveBatch, topics::kRecorderBatch}));
  // On a test bus there is nothing to send them with.
  EXPECT_EQ(io.live_batcher(), nullptr);
  EXPECT_EQ(io.batcher(), nullptr);
}

TEST(TopicTapBatches, WithoutBatchesEveryTopicIsReadAlone) {
  TestBus bus;
  NodeIo io(bus, ServiceContext{});
  TopicTap tap(io, topics::recorded_topics());
  bus.feed(topics::wheel_state(core::Side::left), state_at(3));
  std::vector<std::uint64_t> seqs;
  EXPECT_EQ(tap.drain([&](const TappedSample& s) { seqs.push_back(s.seq); }), 1u);
  EXPECT_EQ(seqs, std::vector<std::uint64_t>{3});
}

TEST(BatchedInLockstep, ThePerTickTopicsAndNoOthers) {
  for (core::Side side : core::kSides) {
    EXPECT_TRUE(topics::batched_in_lockstep(topics::wheel_state(side)));
    EXPECT_TRUE(topics::batched_in_lockstep(topics::wheel_command(side)));
    EXPECT_TRUE(topics::batched_in_lockstep(topics::wheel_setpoint(side)));
  }
  EXPECT_TRUE(topics::batched_in_lockstep(topics::kBodyCommand));
  EXPECT_TRUE(topics::batched_in_lockstep(topics::kOdometry));
  EXPECT_TRUE(topics::batched_in_lockstep(topics::kGroundTruth));
  // Status, link health, parameter changes: any writer, any time; the
  // digests are batches already.
  EXPECT_FALSE(topics::batched_in_lockstep(topics::kStatus));
  EXPECT_FALSE(topics::batched_in_lockstep(topics::kLinkHealth));
  EXPECT_FALSE(topics::batched_in_lockstep(topics::kParameterChange));
  EXPECT_FALSE(topics::batched_in_lockstep(topics::kTickDigest));
  EXPECT_FALSE(topics::batched_in_lockstep(topics::kOdometryResume));
}

}  // namespace
