// The scenario node, driven without DDS. In real time: on each left-wheel
// state it sends the reference that takes effect one tick later, stamped
// with that time. In lockstep: on each tick digest, the references of the
// ticks up to kAheadTicks past its newest tick, in one sample.
#include <gtest/gtest.h>

#include "ddsbot_node/topics.hpp"
#include "node_test.hpp"
#include "scenario_node.hpp"

namespace ddsbot::testing {
namespace {

using core::Side;

std::vector<core::Segment> hold_then_step() {
  core::Segment hold;
  hold.kind = core::SegmentKind::hold;
  hold.duration_s = 1.0;
  hold.velocity_rad_s = 0.0;
  core::Segment step = hold;
  step.kind = core::SegmentKind::step;
  step.duration_s = 3.0;
  step.velocity_rad_s = 1.0;
  return {hold, step};
}

TEST(ScenarioNode, SendsEachTicksReferenceOneTickAhead) {
  TestBus bus;
  NodeIo io = test_io(bus, "scenario");
  scenario::ScenarioNode node({hold_then_step(), 10 * kMs, false}, io);
  node.start(at(0));
  auto left = bus.written<msg::WheelSetpoint>(topics::wheel_setpoint(Side::left), true);
  ASSERT_EQ(left.size(), 1u);  // tick 0's, at start
  EXPECT_EQ(left[0].header().stamp_ns(), 0);
  EXPECT_EQ(left[0].velocity_rad_s(), 0.0);
  // State of tick 99 (0.99 s): the reference for 1.00 s, the step's first tick.
  bus.feed(topics::wheel_state(Side::left), wheel_state(98, 980 * kMs, 0));
  bus.feed(topics::wheel_state(Side::left), wheel_state(99, 990 * kMs, 0));
  node.react(at(0));
  left = bus.written<msg::WheelSetpoint>(topics::wheel_setpoint(Side::left), true);
  const auto right = bus.written<msg::WheelSetpoint>(topics::wheel_setpoint(Side::right), true);
  ASSERT_GE(left.size(), 2u);
  EXPECT_EQ(left.back().header().stamp_ns(), 1000 * kMs);
  EXPECT_EQ(left.back().velocity_rad_s(), 1.0);
  EXPECT_EQ(left[left.size() - 2].velocity_rad_s(), 0.0);  // 0.99 s: still the hold
  EXPECT_EQ(right.back().velocity_rad_s(), 1.0);
  EXPECT_FALSE(left.back().open_loop());
}

msg::TickDigestBatch digest_of(std::uint64_t first, std::uint64_t last) {
  msg::TickDigestBatch batch;
  for (std::uint64_t seq = first; seq <= last; ++seq) {
    msg::TickDigest tick;
    tick.seq(seq);
    tick.stamp_ns(static_cast<std::int64_t>(seq) * 10 * kMs);
    batch.ticks().push_back(tick);
  }
  return batch;
}

TEST(ScenarioNode, InLockstepSendsTheReferencesAheadOfEachDigest) {
  TestBus bus;
  NodeIo io = test_io(bus, "scenario");
  scenario::ScenarioNode node({hold_then_step(), 10 * kMs, true}, io);
  // At start: ticks 0..191 (kAheadTicks = 192), in one sample.
  node.start(at(0));
  auto ahead = bus.written<msg::ReferencesAhead>(topics::kScenarioAhead, true);
  ASSERT_EQ(ahead.size(), 1u);
  ASSERT_EQ(ahead[0].references().size(), 192u);
  EXPECT_EQ(ahead[0].header().seq(), 0u);
  EXPECT_EQ(ahead[0].header().stamp_ns(), 1910 * kMs);
  for (std::size_t k = 0; k < 192; ++k) {
    const msg::TickReference& r = ahead[0].references()[k];
    ASSERT_FALSE(r.is_body());
    EXPECT_EQ(r.left().header().stamp_ns(), static_cast<std::int64_t>(k) * 10 * kMs);
    EXPECT_EQ(r.right().header().stamp_ns(), r.left().header().stamp_ns());
    // The hold to 1.00 s (tick 100), then the step to 1 rad/s.
    EXPECT_EQ(r.left().velocity_rad_s(), k < 100 ? 0.0 : 1.0) << "tick " << k;
    EXPECT_EQ(r.right().velocity_rad_s(), r.left().velocity_rad_s());
  }
  // The same references on the per-tick topics (for the recorder's batches).
  auto left = bus.written<msg::WheelSetpoint>(topics::wheel_setpoint(Side::left), true);
  ASSERT_EQ(left.size(), 192u);
  EXPECT_EQ(left[100].header().stamp_ns(), 1000 * kMs);
  EXPECT_EQ(left[100].velocity_rad_s(), 1.0);
  EXPECT_EQ(bus.written<msg::WheelSetpoint>(topics::wheel_setpoint(Side::right), true).size(),
            192u);

  // The clock's first digest, ticks 0 and 1: the lead runs to 1 + 192 = 193.
  bus.feed(topics::kTickDigest, digest_of(0, 1));
  node.react(at(0));
  ahead = bus.written<msg::ReferencesAhead>(topics::kScenarioAhead, true);
  ASSERT_EQ(ahead.size(), 1u);
  ASSERT_EQ(ahead[0].references().size(), 2u);  // ticks 192 and 193
  EXPECT_EQ(ahead[0].header().seq(), 1u);
  EXPECT_EQ(ahead[0].references()[0].left().header().stamp_ns(), 1920 * kMs);
  EXPECT_EQ(ahead[0].header().stamp_ns(), 1930 * kMs);

  // Ticks 2..65: to 65 + 192 = 257, 64 more.
  bus.feed(topics::kTickDigest, digest_of(2, 65));
  node.react(at(0));
  ahead = bus.written<msg::ReferencesAhead>(topics::kScenarioAhead, true);
  ASSERT_EQ(ahead.size(), 1u);
  EXPECT_EQ(ahead[0].references().size(), 64u);
  EXPECT_EQ(ahead[0].header().stamp_ns(), 2570 * kMs);
  // A digest of ticks it has answered already (history after a restart of the
  // plant's writer) sends nothing.
  bus.feed(topics::kTickDigest, digest_of(2, 65));
  node.react(at(0));
  EXPECT_TRUE(bus.written<msg::ReferencesAhead>(topics::kScenarioAhead, true).empty());
}

TEST(ScenarioNode, InLockstepARestartedScenarioStartsAtTheClocksNewestTick) {
  TestBus bus;
  NodeIo io = test_io(bus, "scenario");
  scenario::ScenarioNode node({hold_then_step(), 10 * kMs, true}, io);
  node.start(at(0));
  bus.written<msg::ReferencesAhead>(topics::kScenarioAhead, true);
  // The digests say the clock is at tick 1000: nothing between 192 and 999
  // is sent, but 1000..1192.
  bus.feed(topics::kTickDigest, digest_of(937, 1000));
  node.react(at(0));
  const auto ahead = bus.written<msg::ReferencesAhead>(topics::kScenarioAhead, true);
  ASSERT_EQ(ahead.size(), 1u);
  ASSERT_EQ(ahead[0].references().size(), 193u);
  // 10 s is past the schedule's 4 s: the robot is held still, a body stop.
  const msg::TickReference& first = ahead[0].references().front();
  ASSERT_TRUE(first.is_body());
  EXPECT_EQ(first.body().header().stamp_ns(), 10'000 * kMs);
  EXPECT_EQ(first.body().linear_m_s(), 0.0);
  EXPECT_EQ(first.body().angular_rad_s(), 0.0);
  EXPECT_EQ(ahead[0].references().back().body().header().stamp_ns(), 11'920 * kMs);
  EXPECT_EQ(bus.written<msg::BodyCommand>(topics::kBodyCommand, true).size(), 193u);
}

}  // namespace
}  // namespace ddsbot::testing
