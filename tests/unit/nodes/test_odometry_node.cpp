// The odometry node, driven without DDS: both wheels' states paired by seq,
// the pose integrated as the exact arc worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "ddsbot_node/topics.hpp"
#include "node_test.hpp"
#include "odometry_node.hpp"
#include "seed_robot.hpp"

namespace ddsbot::testing {
namespace {

using core::Side;

TEST(OdometryNode, PairsTheWheelsBySeqAndIntegratesTheArc) {
  TestBus bus;
  NodeIo io = test_io(bus, "odometry");
  odometry::OdometryNode node(
      odometry::OdometryParams{seed_robot(), core::IntegrationMethod::exact, false}, io);
  const auto feed = [&](Side side, std::uint64_t seq, std::int64_t counts) {
    bus.feed(topics::wheel_state(side), wheel_state(seq, static_cast<std::int64_t>(seq) * 10 * kMs,
                                                    counts));
  };
  feed(Side::left, 0, 0);
  feed(Side::right, 0, 0);
  // Tick 1 of the left wheel alone: no pair yet, no estimate.
  feed(Side::left, 1, 100);
  node.react(at(0));
  auto out = bus.written<msg::OdometryEstimate>(topics::kOdometry, true);
  ASSERT_EQ(out.size(), 1u);  // tick 0
  EXPECT_EQ(out[0].x_m(), 0.0);
  // Both wheels 100 counts: 100 * 2*pi/3200 * 0.035 = 0.00687223 m straight ahead.
  feed(Side::right, 1, 100);
  node.react(at(0));
  out = bus.written<msg::OdometryEstimate>(topics::kOdometry, true);
  ASSERT_EQ(out.size(), 1u);
  const double d = 100.0 * kTwoPi / 3200.0 * 0.035;
  EXPECT_EQ(out[0].header().seq(), 1u);
  EXPECT_NEAR(out[0].x_m(), d, 1e-15);
  EXPECT_NEAR(out[0].y_m(), 0.0, 1e-15);
  EXPECT_NEAR(out[0].phi_rad(), 0.0, 1e-15);
  // Then the right wheel alone, 100 counts more: the robot pivots about the
  // left tyre. dphi = d / b = 0.0343612 rad, the axle's middle on a circle of
  // radius R = b/2 = 0.1 m: dx = R*sin(dphi), dy = R*(1 - cos(dphi)).
  feed(Side::left, 2, 100);
  feed(Side::right, 2, 200);
  node.react(at(0));
  out = bus.written<msg::OdometryEstimate>(topics::kOdometry, true);
  ASSERT_EQ(out.size(), 1u);
  const double dphi = d / 0.20;
  EXPECT_NEAR(out[0].phi_rad(), dphi, 1e-15);
  EXPECT_NEAR(out[0].x_m(), d + 0.1 * std::sin(dphi), 1e-15);
  EXPECT_NEAR(out[0].y_m(), 0.1 * (1.0 - std::cos(dphi)), 1e-15);
  // The counts it came from travel with it, for a restarted estimator.
  EXPECT_EQ(out[0].left_counts(), 100);
  EXPECT_EQ(out[0].right_counts(), 200);
}

msg::TickDigest digest_tick(std::uint64_t seq, std::int64_t left_counts, std::int64_t right_counts) {
  msg::TickDigest tick;
  tick.seq(seq);
  tick.stamp_ns(static_cast<std::int64_t>(seq) * 10 * kMs);
  tick.left_counts(left_counts);
  tick.right_counts(right_counts);
  return tick;
}

TEST(OdometryNode, TellsTheLauncherItsNewestEstimateOncePerBatchOfTicks) {
  TestBus bus;
  NodeIo io = test_io(bus, "odometry");
  odometry::OdometryNode node(
      odometry::OdometryParams{seed_robot(), core::IntegrationMethod::exact, true}, io);
  // Ticks 0..4 in one digest, both wheels 100 counts a tick.
  msg::TickDigestBatch batch;
  for (std::uint64_t seq = 0; seq <= 4; ++seq) {
    const auto counts = static_cast<std::int64_t>(seq) * 100;
    batch.ticks().push_back(digest_tick(seq, counts, counts));
  }
  bus.feed(topics::kTickDigest, batch);
  node.react(at(0));
  // Every tick on the estimate topic; only the newest on the monitor's.
  EXPECT_EQ(bus.written<msg::OdometryEstimate>(topics::kOdometry, true).size(), 5u);
  auto monitor = bus.written<msg::OdometryEstimate>(topics::kMonitorOdometry, true);
  ASSERT_EQ(monitor.size(), 1u);
  // 400 counts straight ahead: 400 * 2*pi/3200 * 0.035 = 0.0274889 m.
  EXPECT_EQ(monitor[0].header().seq(), 4u);
  EXPECT_EQ(monitor[0].header().stamp_ns(), 40 * kMs);
  EXPECT_NEAR(monitor[0].x_m(), 400.0 * kTwoPi / 3200.0 * 0.035, 1e-15);
  EXPECT_EQ(monitor[0].left_counts(), 400);
  // A react with nothing new says nothing.
  node.react(at(0));
  EXPECT_TRUE(bus.written<msg::OdometryEstimate>(topics::kMonitorOdometry, true).empty());
  // Tick 5 alone: the monitor has it.
  msg::TickDigestBatch next;
  next.ticks().push_back(digest_tick(5, 500, 500));
  bus.feed(topics::kTickDigest, next);
  node.react(at(0));
  monitor = bus.written<msg::OdometryEstimate>(topics::kMonitorOdometry, true);
  ASSERT_EQ(monitor.size(), 1u);
  EXPECT_EQ(monitor[0].header().seq(), 5u);
}

}  // namespace
}  // namespace ddsbot::testing
