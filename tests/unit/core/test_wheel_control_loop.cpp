// One wheel's controller: states and references in, commands out, and the
// fail-safe rules that command 0 V whenever there is doubt.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <optional>

#include "ddsbot_core/kinematics.hpp"
#include "ddsbot_core/velocity_estimator.hpp"
#include "ddsbot_core/wheel_control_loop.hpp"

namespace {

using ddsbot::core::BodyTwist;
using ddsbot::core::CommandReason;
using ddsbot::core::DiffDriveKinematics;
using ddsbot::core::make_velocity_estimator;
using ddsbot::core::ReferenceSource;
using ddsbot::core::Side;
using ddsbot::core::VelocityEstimatorKind;
using ddsbot::core::VoltageCommand;
using ddsbot::core::WheelControlLoop;
using ddsbot::core::WheelControlLoopParams;
using ddsbot::core::WheelStateSample;

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kTick = 10 * kMs;  // 10 ms sample period

WheelControlLoopParams loop_params(Side side, ReferenceSource source = ReferenceSource::any,
                                   bool wait = false) {
  WheelControlLoopParams p;
  p.side = side;
  p.source = source;
  p.reference_timeout_s = 0.5;
  p.controller.kp_v_s_per_rad = 2.0;
  p.controller.ki_v_per_rad = 0.0;
  p.controller.feedforward_v_s_per_rad = 0.0;
  p.controller.limit_v = 7.8;
  p.wait_for_reference = wait;
  return p;
}

WheelControlLoop make_loop(const WheelControlLoopParams& p) {
  return WheelControlLoop(p, DiffDriveKinematics(0.035, 0.20),
                          make_velocity_estimator(VelocityEstimatorKind::difference, 3200));
}

WheelStateSample state(std::uint64_t seq, double position_rad) {
  return WheelStateSample{seq, static_cast<std::int64_t>(seq) * kTick, position_rad};
}

VoltageCommand command_for(WheelControlLoop& loop, const WheelStateSample& s) {
  loop.on_state(s);
  const std::optional<VoltageCommand> c = loop.next_command();
  EXPECT_TRUE(c.has_value());
  return c.value_or(VoltageCommand{});
}

TEST(WheelControlLoop, EveryEstimatorKindHasAnEstimator) {
  EXPECT_NE(make_velocity_estimator(VelocityEstimatorKind::difference, 3200), nullptr);
}

TEST(WheelControlLoop, NoSetpointYetCommandsZero) {
  WheelControlLoop loop = make_loop(loop_params(Side::left));
  command_for(loop, state(1, 0.0));
  const VoltageCommand c = command_for(loop, state(2, 0.05));  // moving, but no goal
  EXPECT_EQ(c.reason, CommandReason::no_reference);
  EXPECT_EQ(c.voltage_v, 0.0);
  EXPECT_EQ(c.state_seq, 2u);
  EXPECT_EQ(c.stamp_ns, 2 * kTick);
}

TEST(WheelControlLoop, ProportionalLawOnTheDifferenceQuotient) {
  WheelControlLoop loop = make_loop(loop_params(Side::left));
  loop.on_wheel_setpoint(0, 2.0);
  // The first state has no predecessor: no speed estimate, 0 V.
  const VoltageCommand first = command_for(loop, state(1, 0.30));
  EXPECT_EQ(first.reason, CommandReason::no_velocity);
  EXPECT_EQ(first.voltage_v, 0.0);
  // measured = (0.31 - 0.30)/0.01 s = 1.0 rad/s; u = 2*(2 - 1) = 2 V.
  const VoltageCommand second = command_for(loop, state(2, 0.31));
  EXPECT_EQ(second.reason, CommandReason::control);
  // Tolerance: 0.31 - 0.30 carries ~1e-17 rad of rounding, /0.01 -> 1e-15 rad/s.
  EXPECT_NEAR(second.measured_rad_s, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(second.reference_rad_s, 2.0);
  EXPECT_NEAR(second.voltage_v, 2.0, 1e-12);
  // measured = (0.36 - 0.31)/0.01 = 5 rad/s; u = 2*(2 - 5) = -6 V.
  const VoltageCommand third = command_for(loop, state(3, 0.36));
  EXPECT_NEAR(third.measured_rad_s, 5.0, 1e-12);
  EXPECT_NEAR(third.voltage_v, -6.0, 1e-11);
  // measured = (0.26 - 0.36)/0.01 = -10 rad/s; u = 2*(2 + 10) = 24 -> saturated 7.8 V.
  const VoltageCommand fourth = command_for(loop, state(4, 0.26));
  EXPECT_DOUBLE_EQ(fourth.voltage_v, 7.8);
}

TEST(WheelControlLoop, ReplayedStatesAreIgnored) {
  // After a rediscovery a writer's history arrives again: states 1..2 twice.
  WheelControlLoop loop = make_loop(loop_params(Side::left));
  loop.on_wheel_setpoint(0, 2.0);
  command_for(loop, state(1, 0.30));
  command_for(loop, state(2, 0.31));
  loop.on_state(state(1, 0.30));
  loop.on_state(state(2, 0.31));
  EXPECT_EQ(loop.pending_states(), 0u);
  EXPECT_FALSE(loop.next_command().has_value());
  // The next new state is answered as if nothing had happened:
  // measured (0.36 - 0.31)/0.01 = 5 rad/s, u = 2*(2 - 5) = -6 V.
  const VoltageCommand third = command_for(loop, state(3, 0.36));
  EXPECT_EQ(third.reason, CommandReason::control);
  EXPECT_NEAR(third.voltage_v, -6.0, 1e-11);
}

TEST(WheelControlLoop, SetpointOlderThanTimeoutByStampsCommandsZero) {
  WheelControlLoop loop = make_loop(loop_params(Side::left));
  loop.on_wheel_setpoint(0, 1.0);
  // States 49, 50: 500 ms after the setpoint is exactly the timeout, still valid.
  command_for(loop, state(49, 0.0));
  const VoltageCommand at_timeout = command_for(loop, state(50, 0.0));
  EXPECT_EQ(at_timeout.reason, CommandReason::control);
  EXPECT_NEAR(at_timeout.voltage_v, 2.0, 1e-12);  // 2*(1 - 0)
  // State 51: 510 ms - 0 > 500 ms: stale, 0 V, not the last 2 V.
  const VoltageCommand stale = command_for(loop, state(51, 0.0));
  EXPECT_EQ(stale.reason, CommandReason::stale_reference);
  EXPECT_EQ(stale.voltage_v, 0.0);
  // A fresh setpoint (by stamp) restores control at once; the estimator kept
  // following the states meanwhile: measured (0.01 - 0)/0.01 = 1, u = 2*(3 - 1) = 4 V.
  loop.on_wheel_setpoint(51 * kTick, 3.0);
  const VoltageCommand again = command_for(loop, state(52, 0.01));
  EXPECT_EQ(again.reason, CommandReason::control);
  EXPECT_NEAR(again.voltage_v, 4.0, 1e-12);
}

TEST(WheelControlLoop, MissingStateCommandsZeroForNoVelocity) {
  WheelControlLoop loop = make_loop(loop_params(Side::left));
  loop.on_wheel_setpoint(0, 1.0);
  command_for(loop, state(1, 0.0));
  EXPECT_EQ(command_for(loop, state(2, 0.0)).reason, CommandReason::control);
  // Seq 3 is lost: state 4 has no consecutive predecessor.
  const VoltageCommand gap = command_for(loop, state(4, 0.02));
  EXPECT_EQ(gap.reason, CommandReason::no_velocity);
  EXPECT_EQ(gap.voltage_v, 0.0);
  EXPECT_DOUBLE_EQ(gap.reference_rad_s, 1.0);
  // Seq 5 follows 4: (0.025 - 0.02)/0.01 = 0.5 rad/s, u = 2*(1 - 0.5) = 1 V.
  const VoltageCommand after = command_for(loop, state(5, 0.025));
  EXPECT_EQ(after.reason, CommandReason::control);
  EXPECT_NEAR(after.voltage_v, 1.0, 1e-12);
}

TEST(WheelControlLoop, BodyCommandGoesThroughKinematics) {
  // v = 0.03 m/s, omega = 0.3 rad/s: right wheel (0.03 + 0.03)/0.035 = 1.7142857 rad/s,
  // left wheel 0.
  WheelControlLoop right = make_loop(loop_params(Side::right));
  WheelControlLoop left = make_loop(loop_params(Side::left));
  for (WheelControlLoop* loop : {&right, &left}) {
    loop->on_body_command(0, BodyTwist{0.03, 0.3});
    command_for(*loop, state(1, 0.0));
  }
  const VoltageCommand r = command_for(right, state(2, 0.0));
  EXPECT_NEAR(r.reference_rad_s, 1.7142857143, 1e-9);
  EXPECT_NEAR(r.voltage_v, 2.0 * 1.7142857143, 1e-9);  // 3.4285714 V
  const VoltageCommand l = command_for(left, state(2, 0.0));
  EXPECT_NEAR(l.reference_rad_s, 0.0, 1e-15);
  EXPECT_NEAR(l.voltage_v, 0.0, 1e-14);
  EXPECT_EQ(l.reason, CommandReason::control);
}

TEST(WheelControlLoop, NewestStampWinsBetweenWheelSetpointAndBodyCommand) {
  WheelControlLoop loop = make_loop(loop_params(Side::right));
  loop.on_wheel_setpoint(100 * kMs, 1.0);
  loop.on_body_command(50 * kMs, BodyTwist{0.03, 0.0});  // older: ignored
  command_for(loop, state(20, 0.0));
  EXPECT_DOUBLE_EQ(command_for(loop, state(21, 0.0)).reference_rad_s, 1.0);
  loop.on_body_command(150 * kMs, BodyTwist{0.03, 0.0});  // newer: 0.03/0.035 = 0.857142857
  EXPECT_NEAR(command_for(loop, state(22, 0.0)).reference_rad_s, 0.857142857143, 1e-11);
  loop.on_wheel_setpoint(140 * kMs, 5.0);  // older than the body command: ignored
  EXPECT_NEAR(command_for(loop, state(23, 0.0)).reference_rad_s, 0.857142857143, 1e-11);
  loop.on_wheel_setpoint(240 * kMs, -1.0);
  EXPECT_DOUBLE_EQ(command_for(loop, state(24, 0.0)).reference_rad_s, -1.0);
}

TEST(WheelControlLoop, SourceFilterIgnoresTheOtherKind) {
  WheelControlLoop wheel_only = make_loop(loop_params(Side::left, ReferenceSource::wheel));
  wheel_only.on_body_command(0, BodyTwist{0.03, 0.0});
  command_for(wheel_only, state(1, 0.0));
  EXPECT_EQ(command_for(wheel_only, state(2, 0.0)).reason, CommandReason::no_reference);

  WheelControlLoop body_only = make_loop(loop_params(Side::left, ReferenceSource::body));
  body_only.on_wheel_setpoint(0, 1.0);
  command_for(body_only, state(1, 0.0));
  EXPECT_EQ(command_for(body_only, state(2, 0.0)).reason, CommandReason::no_reference);
}

TEST(WheelControlLoop, WaitForReferenceHoldsTheStateUntilTheReferenceStampedAtIt) {
  WheelControlLoop loop = make_loop(loop_params(Side::left, ReferenceSource::any, true));
  loop.on_state(state(1, 0.0));                   // stamp 10 ms
  EXPECT_FALSE(loop.next_command().has_value());  // no reference at all
  loop.on_wheel_setpoint(5 * kMs, 1.0);           // older than the state
  EXPECT_FALSE(loop.next_command().has_value());
  // A later one alone means the one for this state was lost on the way (the
  // lockstep scenario stamps one per tick): answering with the 5 ms value
  // would depend on that loss.
  loop.on_wheel_setpoint(40 * kMs, 3.0);
  EXPECT_FALSE(loop.next_command().has_value());
  EXPECT_EQ(loop.pending_states(), 1u);
  loop.on_wheel_setpoint(10 * kMs, 1.0);  // stamped exactly at the state: answers it
  const auto first = loop.next_command();
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->state_seq, 1u);
  EXPECT_EQ(first->reason, CommandReason::no_velocity);  // first state: no estimate yet
  EXPECT_EQ(loop.pending_states(), 0u);

  loop.on_state(state(2, 0.005));  // 20 ms
  loop.on_state(state(3, 0.010));  // 30 ms
  EXPECT_FALSE(loop.next_command().has_value());
  loop.on_body_command(20 * kMs, BodyTwist{0.0, 0.0});  // answers state 2, not 3
  const auto second = loop.next_command();
  ASSERT_TRUE(second.has_value());
  EXPECT_EQ(second->state_seq, 2u);
  // Body stop -> reference 0; measured (0.005 - 0)/0.01 = 0.5: u = 2*(0 - 0.5) = -1 V.
  EXPECT_NEAR(second->voltage_v, -1.0, 1e-12);
  EXPECT_FALSE(loop.next_command().has_value());  // state 3 still waits
  EXPECT_EQ(loop.pending_states(), 1u);
  loop.on_wheel_setpoint(30 * kMs, 1.0);
  const auto third = loop.next_command();
  ASSERT_TRUE(third.has_value());
  EXPECT_EQ(third->state_seq, 3u);
  // measured (0.010 - 0.005)/0.01 = 0.5: u = 2*(1 - 0.5) = 1 V.
  EXPECT_NEAR(third->voltage_v, 1.0, 1e-12);
}

TEST(WheelControlLoop, TheNewestStateAgainRepeatsItsAnswerOnce) {
  // Lockstep re-sends a tick whose answer was lost: the same command again,
  // not computed twice (the estimator would see a zero-length interval).
  WheelControlLoop loop = make_loop(loop_params(Side::left));
  loop.on_wheel_setpoint(0, 2.0);
  command_for(loop, state(1, 0.30));
  // measured (0.31 - 0.30)/0.01 = 1 rad/s: u = 2*(2 - 1) = 2 V.
  const VoltageCommand answer = command_for(loop, state(2, 0.31));
  EXPECT_FALSE(loop.take_repeat().has_value());  // nothing asked again yet
  loop.on_state(state(2, 0.31));
  EXPECT_FALSE(loop.next_command().has_value());
  const auto repeat = loop.take_repeat();
  ASSERT_TRUE(repeat.has_value());
  EXPECT_EQ(repeat->state_seq, 2u);
  EXPECT_NEAR(repeat->voltage_v, 2.0, 1e-12);
  EXPECT_EQ(repeat->voltage_v, answer.voltage_v);
  EXPECT_FALSE(loop.take_repeat().has_value());  // once per arrival
  // An older state again is a replay, not a question.
  loop.on_state(state(1, 0.30));
  EXPECT_FALSE(loop.take_repeat().has_value());
  // And the next tick is computed from state 2, as without the repeat:
  // measured (0.36 - 0.31)/0.01 = 5 rad/s: u = 2*(2 - 5) = -6 V.
  const VoltageCommand third = command_for(loop, state(3, 0.36));
  EXPECT_NEAR(third.voltage_v, -6.0, 1e-11);
}

TEST(WheelControlLoop, AStateAgainBeforeItsAnswerIsNoRepeat) {
  WheelControlLoop loop = make_loop(loop_params(Side::left, ReferenceSource::any, true));
  loop.on_state(state(1, 0.0));
  loop.on_state(state(1, 0.0));  // re-sent while still waiting for its reference
  EXPECT_FALSE(loop.take_repeat().has_value());
  EXPECT_EQ(loop.pending_states(), 1u);
  loop.on_wheel_setpoint(10 * kMs, 1.0);
  ASSERT_TRUE(loop.next_command().has_value());
  EXPECT_FALSE(loop.next_command().has_value());  // answered once
}

TEST(WheelControlLoop, WithoutWaitingStatesAreAnsweredInOrderImmediately) {
  WheelControlLoop loop = make_loop(loop_params(Side::left));
  loop.on_state(state(1, 0.0));
  loop.on_state(state(2, 0.0));
  EXPECT_EQ(loop.pending_states(), 2u);
  const auto a = loop.next_command();
  const auto b = loop.next_command();
  ASSERT_TRUE(a.has_value());
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(a->state_seq, 1u);
  EXPECT_EQ(b->state_seq, 2u);
  EXPECT_FALSE(loop.next_command().has_value());
}

TEST(WheelControlLoop, LosingTheReferenceClearsTheIntegrator) {
  WheelControlLoopParams p = loop_params(Side::left);
  p.controller.ki_v_per_rad = 10.0;
  WheelControlLoop loop = make_loop(p);
  loop.on_wheel_setpoint(0, 1.0);
  command_for(loop, state(1, 0.0));  // no estimate yet
  // Stalled wheel, e = 1: integral +10*1*0.01 = 0.1 V per state; after states
  // 2..50 (49 of them) u = 2 + 4.9 = 6.9 V.
  VoltageCommand c;
  for (std::uint64_t seq = 2; seq <= 50; ++seq) c = command_for(loop, state(seq, 0.0));
  EXPECT_NEAR(c.voltage_v, 6.9, 1e-9);
  // State 51 (510 ms) finds the setpoint stale: 0 V, and the integral is dropped.
  EXPECT_EQ(command_for(loop, state(51, 0.0)).reason, CommandReason::stale_reference);
  loop.on_wheel_setpoint(51 * kTick, 1.0);
  // Fresh again: u = 2*1 + 0.1 = 2.1 V, not 2 + 4.9 + 0.1 = 7.0 V.
  EXPECT_NEAR(command_for(loop, state(52, 0.0)).voltage_v, 2.1, 1e-9);
}

TEST(WheelControlLoop, DescribesReasons) {
  EXPECT_STREQ(ddsbot::core::describe(CommandReason::control), "control");
  EXPECT_STREQ(ddsbot::core::describe(CommandReason::no_reference), "no setpoint yet");
  EXPECT_STREQ(ddsbot::core::describe(CommandReason::stale_reference), "setpoint timed out");
  EXPECT_STREQ(ddsbot::core::describe(CommandReason::no_velocity),
               "no velocity estimate (missing state)");
}

}  // namespace

namespace {

TEST(WheelControlLoop, AReferenceAheadOfTheStateWaitsForItsTick) {
  // The scenario publishes the reference for tick k+1 as soon as it sees tick k,
  // so it can arrive before the controller has answered tick k.
  WheelControlLoop loop = make_loop(loop_params(Side::left, ReferenceSource::any, true));
  loop.on_wheel_setpoint(10 * kMs, 1.0);  // for tick 1
  loop.on_wheel_setpoint(20 * kMs, 3.0);  // for tick 2, early
  command_for(loop, state(1, 0.0));       // no estimate yet
  // Tick 1 hereafter would still use 1.0; tick 2 uses 3.0 with measured
  // (0.004 - 0)/0.01 = 0.4 rad/s: u = 2*(3 - 0.4) = 5.2 V.
  const VoltageCommand second = command_for(loop, state(2, 0.004));
  EXPECT_DOUBLE_EQ(second.reference_rad_s, 3.0);
  EXPECT_NEAR(second.voltage_v, 5.2, 1e-12);

  WheelControlLoop other = make_loop(loop_params(Side::left, ReferenceSource::any, true));
  other.on_wheel_setpoint(10 * kMs, 1.0);
  other.on_wheel_setpoint(20 * kMs, 3.0);
  other.on_state(state(1, 0.0));
  const auto first = other.next_command();
  ASSERT_TRUE(first.has_value());
  EXPECT_DOUBLE_EQ(first->reference_rad_s, 1.0);  // not the later 3.0
}

TEST(WheelControlLoop, HoldsTheLockstepScenariosLeadOfReferences) {
  // In lockstep the scenario sends up to 192 ticks ahead of the digest it
  // answers, which is itself up to 64 ticks old: 256 references ahead, each
  // kept for its own tick. Tick k's setpoint is k/100 rad/s; with every
  // state at position 0 the measured speed is 0, so u = 2*(k/100) V.
  WheelControlLoop loop = make_loop(loop_params(Side::left, ReferenceSource::any, true));
  for (std::uint64_t k = 0; k < 256; ++k) {
    loop.on_wheel_setpoint(static_cast<std::int64_t>(k) * kTick, static_cast<double>(k) / 100.0);
  }
  // One late and out of order (a replay of tick 7's): it replaces it in place.
  loop.on_wheel_setpoint(7 * kTick, 0.07);
  for (std::uint64_t k = 0; k < 256; ++k) {
    loop.on_state(state(k, 0.0));
    const std::optional<VoltageCommand> c = loop.next_command();
    ASSERT_TRUE(c.has_value()) << "tick " << k;
    EXPECT_DOUBLE_EQ(c->reference_rad_s, static_cast<double>(k) / 100.0) << "tick " << k;
    if (k > 0) {  // tick 0 has no speed estimate yet
      EXPECT_NEAR(c->voltage_v, 2.0 * static_cast<double>(k) / 100.0, 1e-12) << "tick " << k;
    }
  }
}

TEST(WheelControlLoop, OnlyAReferenceAheadIsNoReferenceYet) {
  WheelControlLoop loop = make_loop(loop_params(Side::left));
  loop.on_wheel_setpoint(50 * kMs, 1.0);
  const VoltageCommand c = command_for(loop, state(1, 0.0));  // stamped 10 ms
  EXPECT_EQ(c.reason, CommandReason::no_reference);
  EXPECT_EQ(c.voltage_v, 0.0);
}

}  // namespace

namespace {

using ddsbot::core::ControllerSettings;
using ddsbot::core::RobotParams;

RobotParams two_motor_robot() {
  RobotParams robot;
  robot.pwm = {7.8, 255};
  robot.motors[Side::left] = {2.2, 5.0};
  robot.motors[Side::right] = {2.5, 4.0};
  return robot;
}

TEST(WheelLoopParams, FeedforwardIsOneOverEachWheelsOwnK) {
  ControllerSettings settings;
  settings.kp_v_s_per_rad = 2.0;
  settings.setpoint_timeout_s = 0.5;
  settings.setpoint_source = ReferenceSource::body;
  const RobotParams robot = two_motor_robot();
  EXPECT_EQ(ddsbot::core::wheel_loop_params(robot, settings, Side::left, false)
                .controller.feedforward_v_s_per_rad,
            0.0);  // off unless asked for
  settings.feedforward = true;
  const auto left = ddsbot::core::wheel_loop_params(robot, settings, Side::left, true);
  const auto right = ddsbot::core::wheel_loop_params(robot, settings, Side::right, false);
  EXPECT_NEAR(left.controller.feedforward_v_s_per_rad, 1.0 / 2.2, 1e-15);
  EXPECT_NEAR(right.controller.feedforward_v_s_per_rad, 0.4, 1e-15);  // 1/2.5
  // Saturation at the battery; the rest passes through.
  EXPECT_EQ(left.controller.limit_v, 7.8);
  EXPECT_EQ(left.controller.kp_v_s_per_rad, 2.0);
  EXPECT_EQ(left.source, ReferenceSource::body);
  EXPECT_EQ(left.reference_timeout_s, 0.5);
  EXPECT_TRUE(left.wait_for_reference);
  EXPECT_FALSE(right.wait_for_reference);
  EXPECT_EQ(right.side, Side::right);
}

TEST(WheelLoopParams, DefaultGainMeetsTheCoursesTwentyPercentRule) {
  // K*Kp = 2.2*2.0 = 4.4 -> 4.4/5.4 = 0.8148: within 20 % of the setpoint.
  EXPECT_NEAR(ddsbot::core::p_steady_state_fraction(2.0, {2.2, 5.0}), 4.4 / 5.4, 1e-15);
  // The course's limit: K*Kp = 4 gives exactly 0.8.
  EXPECT_NEAR(ddsbot::core::p_steady_state_fraction(4.0 / 2.2, {2.2, 5.0}), 0.8, 1e-15);
}

}  // namespace

namespace {

// Open loop (course §3.3): the experiment's voltage goes to the motor as it is,
// whatever the wheel does, and times out to 0 V like any reference.
TEST(WheelControlLoop, OpenLoopVoltagePassesStraightThrough) {
  WheelControlLoop loop = make_loop(loop_params(Side::left));
  loop.on_wheel_voltage(0, 3.0);
  command_for(loop, state(1, 0.0));
  // Moving at 0.1 rad / 10 ms = 10 rad/s: a P loop would now push back with
  // 2*(0 - 10) = -20 V; open loop still applies the 3 V asked for.
  const VoltageCommand c = command_for(loop, state(2, 0.1));
  EXPECT_EQ(c.reason, CommandReason::open_loop);
  EXPECT_DOUBLE_EQ(c.voltage_v, 3.0);
  EXPECT_DOUBLE_EQ(c.measured_rad_s, 10.0);
}

TEST(WheelControlLoop, OpenLoopVoltageIsClampedAtTheBattery) {
  WheelControlLoop loop = make_loop(loop_params(Side::left));
  loop.on_wheel_voltage(0, -12.0);
  EXPECT_DOUBLE_EQ(command_for(loop, state(1, 0.0)).voltage_v, -7.8);
}

TEST(WheelControlLoop, OpenLoopVoltageTimesOutToZero) {
  WheelControlLoop loop = make_loop(loop_params(Side::left));
  loop.on_wheel_voltage(0, 3.0);
  // Tick 50 is 0.5 s after the voltage: still in force; tick 51 is past it.
  EXPECT_DOUBLE_EQ(command_for(loop, state(50, 0.0)).voltage_v, 3.0);
  const VoltageCommand c = command_for(loop, state(51, 0.0));
  EXPECT_EQ(c.reason, CommandReason::stale_reference);
  EXPECT_EQ(c.voltage_v, 0.0);
}

TEST(WheelControlLoop, ASpeedAfterAVoltageClosesTheLoopAgain) {
  WheelControlLoop loop = make_loop(loop_params(Side::left));
  loop.on_wheel_voltage(0, 3.0);
  loop.on_wheel_setpoint(2 * kTick, 1.0);
  EXPECT_DOUBLE_EQ(command_for(loop, state(1, 0.0)).voltage_v, 3.0);
  // Tick 2 at 0 rad/s: the P law, 2*(1 - 0) = 2 V.
  const VoltageCommand c = command_for(loop, state(2, 0.0));
  EXPECT_EQ(c.reason, CommandReason::control);
  EXPECT_DOUBLE_EQ(c.voltage_v, 2.0);
}

}  // namespace
