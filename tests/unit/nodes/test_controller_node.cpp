// The wheel controller's node, driven without DDS: states and setpoints in,
// commands out, against the P law worked by hand.
#include <gtest/gtest.h>

#include "controller_node.hpp"
#include "ddsbot_node/topics.hpp"
#include "node_test.hpp"
#include "seed_robot.hpp"

namespace ddsbot::testing {
namespace {

using core::Side;

controller::ControllerParams p_controller() {
  controller::ControllerParams params;
  params.robot = seed_robot();
  params.settings.kp_v_s_per_rad = 2.0;
  params.settings.setpoint_timeout_s = 0.5;
  params.settings.velocity_estimator = core::VelocityEstimatorKind::difference;
  params.side = Side::left;
  return params;
}

TEST(ControllerNode, AnswersEachStateWithThePLawOnTheDifferenceQuotient) {
  TestBus bus;
  NodeIo io = test_io(bus, "controller_left");
  controller::ControllerNode node(p_controller(), io);
  const std::string states = topics::wheel_state(Side::left);
  const std::string commands = topics::wheel_command(Side::left);
  bus.feed(topics::wheel_setpoint(Side::left), wheel_setpoint(1.0, 0));
  bus.feed(states, wheel_state(0, 0, 0));
  node.react(at(0));
  // Tick 0 has no previous count: no speed yet, 0 V.
  auto out = bus.written<msg::WheelCommand>(commands, true);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].state_seq(), 0u);
  EXPECT_EQ(out[0].voltage_v(), 0.0);
  // 20 counts in 10 ms: 20 * 2*pi/3200 / 0.01 = 3.92699 rad/s; the P law
  // 2.0 * (1 - 3.92699) = -5.85398 V, inside the 7.8 V battery.
  bus.feed(states, wheel_state(1, 10 * kMs, 20));
  node.react(at(10 * kMs));
  out = bus.written<msg::WheelCommand>(commands, true);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].state_seq(), 1u);
  EXPECT_EQ(out[0].header().stamp_ns(), 10 * kMs);
  EXPECT_NEAR(out[0].voltage_v(), 2.0 * (1.0 - 20.0 * kTwoPi / 3200.0 / 0.01), 1e-12);
  // 5 counts more: 0.98175 rad/s; 2.0 * (1 - 0.98175) = 0.03650 V.
  bus.feed(states, wheel_state(2, 20 * kMs, 25));
  node.react(at(20 * kMs));
  out = bus.written<msg::WheelCommand>(commands, true);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].voltage_v(), 2.0 * (1.0 - 5.0 * kTwoPi / 3200.0 / 0.01), 1e-12);
}

msg::ParameterChange gain_change(double kp, std::int64_t from_ns, const char* source) {
  msg::ParameterChange change;
  change.header().stamp_ns(from_ns);
  change.key("controller.kp_v_s_per_rad");
  change.value(kp);
  change.source(source);
  return change;
}

TEST(ControllerNode, IsReadyOnlyOnceItHasLaunchSetsChangesAndAppliesThemFromTheirTick) {
  TestBus bus;
  NodeIo io = test_io(bus, "controller_left");
  controller::ControllerParams params = p_controller();
  params.launch_changes = 1;
  controller::ControllerNode node(params, io);
  EXPECT_FALSE(node.ready());
  // Another writer's change (ddsbot set) is not the launcher's.
  bus.feed(topics::kParameterChange, gain_change(3.0, 0, "ddsbot set"));
  EXPECT_FALSE(node.ready());
  EXPECT_EQ(node.status_detail(), "waiting for launch --set's changes (0 of 1)");
  bus.feed(topics::kParameterChange, gain_change(4.0, 10 * kMs, topics::kLaunchSetSource));
  EXPECT_TRUE(node.ready());
  EXPECT_EQ(node.status_detail(), "");
  // Kp 3 from t = 0, 4 from t = 10 ms. At t = 10 ms, 20 counts in 10 ms:
  // 3.92699 rad/s, so 4 * (1 - 3.92699) = -11.708 V, limited to the 7.8 V
  // battery; at t = 20 ms, 5 counts: 0.98175 rad/s, 4 * (1 - 0.98175) =
  // 0.07301 V (Kp 3 would give 0.05476 V, Kp 2 0.03650 V).
  const std::string states = topics::wheel_state(Side::left);
  const std::string commands = topics::wheel_command(Side::left);
  bus.feed(topics::wheel_setpoint(Side::left), wheel_setpoint(1.0, 0));
  bus.feed(states, wheel_state(0, 0, 0));
  node.react(at(0));
  bus.feed(states, wheel_state(1, 10 * kMs, 20));
  node.react(at(10 * kMs));
  bus.feed(states, wheel_state(2, 20 * kMs, 25));
  node.react(at(20 * kMs));
  const auto out = bus.written<msg::WheelCommand>(commands, true);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_NEAR(out[1].voltage_v(), -7.8, 1e-12);
  EXPECT_NEAR(out[2].voltage_v(), 4.0 * (1.0 - 5.0 * kTwoPi / 3200.0 / 0.01), 1e-12);
}

TEST(ControllerNode, WithoutLaunchSetIsReadyAtOnce) {
  TestBus bus;
  NodeIo io = test_io(bus, "controller_left");
  controller::ControllerNode node(p_controller(), io);
  EXPECT_TRUE(node.ready());
  EXPECT_EQ(node.status_detail(), "");
}

TEST(ControllerNode, InLockstepTakesItsWheelsReferencesFromTheScenariosBatchAhead) {
  TestBus bus;
  NodeIo io = test_io(bus, "controller_right");
  controller::ControllerParams params = p_controller();
  params.side = Side::right;
  params.wait_for_reference = true;
  params.references_ahead = true;
  controller::ControllerNode node(params, io);
  const std::string states = topics::wheel_state(Side::right);
  const std::string commands = topics::wheel_command(Side::right);
  // Ticks 0 and 1: left 5 rad/s and right 1 rad/s; tick 2: a body command
  // of 0.035 m/s straight ahead, 0.035 / 0.035 = 1 rad/s on each wheel.
  msg::ReferencesAhead ahead;
  for (std::int64_t k = 0; k < 2; ++k) {
    msg::TickReference tick;
    tick.is_body(false);
    tick.left(wheel_setpoint(5.0, k * 10 * kMs));
    tick.right(wheel_setpoint(1.0, k * 10 * kMs));
    ahead.references().push_back(tick);
  }
  msg::TickReference body;
  body.is_body(true);
  body.body().header().stamp_ns(20 * kMs);
  body.body().linear_m_s(0.035);
  ahead.references().push_back(body);
  bus.feed(topics::kScenarioAhead, ahead);
  bus.feed(states, wheel_state(0, 0, 0));
  bus.feed(states, wheel_state(1, 10 * kMs, 20));
  bus.feed(states, wheel_state(2, 20 * kMs, 25));
  bus.feed(states, wheel_state(3, 30 * kMs, 30));
  node.react(at(0));
  const auto out = bus.written<msg::WheelCommand>(commands, true);
  // Tick 3 has no reference yet: it waits.
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].voltage_v(), 0.0);  // no speed yet
  // The right wheel's 1 rad/s, not the left's 5: 2.0 * (1 - 3.92699) V.
  EXPECT_NEAR(out[1].voltage_v(), 2.0 * (1.0 - 20.0 * kTwoPi / 3200.0 / 0.01), 1e-12);
  // The body's 1 rad/s: 2.0 * (1 - 0.98175) V.
  EXPECT_NEAR(out[2].voltage_v(), 2.0 * (1.0 - 5.0 * kTwoPi / 3200.0 / 0.01), 1e-12);
}

TEST(ControllerNode, AStaleSetpointCommandsZeroAndTheBatteryBoundsTheVoltage) {
  TestBus bus;
  NodeIo io = test_io(bus, "controller_left");
  controller::ControllerNode node(p_controller(), io);
  const std::string states = topics::wheel_state(Side::left);
  const std::string commands = topics::wheel_command(Side::left);
  // 10 rad/s asked of a standing wheel: 2.0 * 10 = 20 V, held to 7.8 V.
  bus.feed(topics::wheel_setpoint(Side::left), wheel_setpoint(10.0, 0));
  bus.feed(states, wheel_state(0, 0, 0));
  bus.feed(states, wheel_state(1, 10 * kMs, 0));
  node.react(at(10 * kMs));
  auto out = bus.written<msg::WheelCommand>(commands, true);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1].voltage_v(), 7.8);
  // Its timeout is 0.5 s of message time: at tick 50 (0.50 s) the setpoint
  // still holds, at tick 51 (0.51 s) it is stale: 0 V.
  for (std::uint64_t seq = 2; seq <= 51; ++seq) {
    bus.feed(states, wheel_state(seq, static_cast<std::int64_t>(seq) * 10 * kMs, 0));
  }
  node.react(at(510 * kMs));
  out = bus.written<msg::WheelCommand>(commands, true);
  ASSERT_EQ(out.size(), 50u);
  EXPECT_EQ(out[48].state_seq(), 50u);
  EXPECT_EQ(out[48].voltage_v(), 7.8);
  EXPECT_EQ(out[49].state_seq(), 51u);
  EXPECT_EQ(out[49].voltage_v(), 0.0);
}

}  // namespace
}  // namespace ddsbot::testing
