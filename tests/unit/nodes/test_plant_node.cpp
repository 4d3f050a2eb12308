// The plant node in lockstep, driven without DDS: it steps only once both
// wheels have answered the tick, and publishes the next tick's states with
// the PWM-quantized voltage and the first-order motor's motion.
#include <gtest/gtest.h>

#include <cmath>

#include "ddsbot_node/topics.hpp"
#include "node_test.hpp"
#include "plant_node.hpp"
#include "seed_robot.hpp"

namespace ddsbot::testing {
namespace {

using core::Side;

plant::PlantParams lockstep_plant() {
  plant::PlantParams params;
  params.robot = seed_robot();
  params.plant.clock = config::PlantClock::lockstep;
  params.plant.lockstep_timeout_s = 5.0;
  params.plant.command_timeout_s = 0.05;
  params.plant.simulation.ground_truth_substeps = 20;
  return params;
}

TEST(PlantNode, StepsOnceBothWheelsAnsweredWithTheQuantizedVoltage) {
  TestBus bus;
  NodeIo io = test_io(bus, "plant");
  plant::PlantNode node(lockstep_plant(), io);
  node.start(at(0));
  for (Side side : core::kSides) {
    const auto states = bus.written<msg::WheelState>(topics::wheel_state(side), true);
    ASSERT_EQ(states.size(), 1u);
    EXPECT_EQ(states[0].header().seq(), 0u);
    EXPECT_EQ(states[0].counts(), 0);
  }
  // The left wheel alone: no step, nothing new.
  bus.feed(topics::wheel_command(Side::left), wheel_command(0, 0, 3.0));
  node.react(at(1 * kMs));
  EXPECT_TRUE(bus.written<msg::WheelState>(topics::wheel_state(Side::left)).empty());
  // Both: tick 1. 3 V through 8-bit PWM of a 7.8 V battery is round(3/7.8*255)
  // = 98 steps, 98/255*7.8 = 2.9976471 V. Over 10 ms from rest the motor
  // (K = 2.2, sigma = 5) turns theta = K*V*(T - (1 - e^(-sigma*T))/sigma)
  // = 6.594824 * (0.01 - 0.00975412) = 1.6215e-3 rad: floor(0.8258) = 0 counts.
  bus.feed(topics::wheel_command(Side::right), wheel_command(0, 0, 3.0));
  node.react(at(2 * kMs));
  const double applied = 98.0 / 255.0 * 7.8;
  for (Side side : core::kSides) {
    const auto states = bus.written<msg::WheelState>(topics::wheel_state(side), true);
    ASSERT_EQ(states.size(), 1u) << core::name(side);
    EXPECT_EQ(states[0].header().seq(), 1u);
    EXPECT_EQ(states[0].header().stamp_ns(), 10 * kMs);
    EXPECT_NEAR(states[0].applied_voltage_v(), applied, 1e-12);
    EXPECT_EQ(states[0].counts(), 0);
  }
  // Tick 2 after 20 ms: theta = 6.594824 * (0.02 - (1 - e^(-0.1))/5)
  // = 6.594824 * 0.00096748 = 6.3804e-3 rad: floor(3.2495) = 3 counts.
  bus.feed(topics::wheel_command(Side::left), wheel_command(1, 10 * kMs, 3.0));
  bus.feed(topics::wheel_command(Side::right), wheel_command(1, 10 * kMs, 3.0));
  node.react(at(3 * kMs));
  const double k_v = 2.2 * applied;
  const double theta = k_v * (0.02 - (1.0 - std::exp(-0.1)) / 5.0);
  for (Side side : core::kSides) {
    const auto states = bus.written<msg::WheelState>(topics::wheel_state(side), true);
    ASSERT_EQ(states.size(), 1u);
    EXPECT_EQ(states[0].counts(), static_cast<std::int64_t>(std::floor(theta * 3200 / kTwoPi)));
    EXPECT_EQ(states[0].counts(), 3);
  }
  // The ground truth of each tick goes out beside it: ticks 0, 1, 2.
  EXPECT_EQ(bus.written<msg::Pose2D>(topics::kGroundTruth).size(), 3u);
}

}  // namespace
}  // namespace ddsbot::testing
