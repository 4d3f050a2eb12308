// The scenario node, driven without DDS: on each left-wheel state it sends
// the reference that takes effect one tick later, stamped with that time.
#include <gtest/gtest.h>

#include "ddsbot_node/topics.hpp"
#include "node_test.hpp"
#include "scenario_node.hpp"

namespace ddsbot::testing {
namespace {

using core::Side;

TEST(ScenarioNode, SendsEachTicksReferenceOneTickAhead) {
  TestBus bus;
  NodeIo io = test_io(bus, "scenario");
  core::Segment hold;
  hold.kind = core::SegmentKind::hold;
  hold.duration_s = 1.0;
  hold.velocity_rad_s = 0.0;
  core::Segment step = hold;
  step.kind = core::SegmentKind::step;
  step.duration_s = 3.0;
  step.velocity_rad_s = 1.0;
  scenario::ScenarioNode node({hold, step}, 10 * kMs, io);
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

}  // namespace
}  // namespace ddsbot::testing
