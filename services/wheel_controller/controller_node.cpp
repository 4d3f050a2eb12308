#include "controller_node.hpp"

#include "ddsbot_config/live_tunable.hpp"
#include "ddsbot_node/convert.hpp"
#include "ddsbot_node/topics.hpp"
#include "ddsbot_core/stamp.hpp"

namespace ddsbot::controller {

ControllerNode::ControllerNode(const ControllerParams& params, NodeIo& io)
    : side_(params.side),
      loop_(core::wheel_loop_params(params.robot, params.settings, params.side,
                                    params.wait_for_reference),
            core::DiffDriveKinematics(params.robot),
            core::make_velocity_estimator(params.settings.velocity_estimator,
                                          params.robot.counts_per_rev)),
      // The control path: best effort (see dds::Channel).
      state_reader_(io.reader<msg::WheelStatePubSubType>(topics::wheel_state(params.side),
                                                         dds::Channel::latest)),
      setpoint_reader_(io.reader<msg::WheelSetpointPubSubType>(topics::wheel_setpoint(params.side),
                                                               dds::Channel::latest)),
      body_reader_(
          io.reader<msg::BodyCommandPubSubType>(topics::kBodyCommand, dds::Channel::latest)),
      change_reader_(io.reader<msg::ParameterChangePubSubType>(topics::kParameterChange)),
      // Reliable: a batch lost would stall the graph until the next.
      ahead_reader_(params.references_ahead ? io.reader<msg::ReferencesAheadPubSubType>(
                                                  topics::kScenarioAhead, dds::Channel::batch)
                                            : Input<msg::ReferencesAheadPubSubType>()),
      settings_(params.settings),
      command_writer_(io.writer<msg::WheelCommandPubSubType>(topics::wheel_command(params.side))),
      trace_(io.trace("state_seq,t_s,reference_rad_s,measured_rad_s,voltage_v,reason")),
      launch_changes_(params.launch_changes) {}

bool ControllerNode::ready() {
  take_changes();
  return launch_changes_taken_ >= launch_changes_;
}

std::string ControllerNode::status_detail() const {
  if (launch_changes_taken_ >= launch_changes_) return {};
  return "waiting for launch --set's changes (" + std::to_string(launch_changes_taken_) + " of " +
         std::to_string(launch_changes_) + ")";
}

Verdict ControllerNode::react(Clock::time_point) {
  drain_inputs();
  publish_ready_commands();
  return Verdict::carry_on();
}

void ControllerNode::take_changes() {
  msg::ParameterChange change;
  while (change_reader_.take(change)) {
    if (change.source() == topics::kLaunchSetSource) ++launch_changes_taken_;
    if (!config::apply_live_value(settings_, change.key(), change.value())) continue;
    loop_.on_settings_change(change.header().stamp_ns(), settings_);
    log::info("wheel %s: %s = %g from t=%.3f s (%s)", core::name(side_), change.key().c_str(),
              change.value(), core::to_s(change.header().stamp_ns()), change.source().c_str());
  }
}

void ControllerNode::drain_inputs() {
  // Changes first: one stamped at a state in this batch applies to it.
  take_changes();
  // References first: in lockstep the state they answer may be in this batch.
  const auto on_setpoint = [this](const msg::WheelSetpoint& setpoint) {
    if (setpoint.open_loop()) {
      loop_.on_wheel_voltage(setpoint.header().stamp_ns(), setpoint.voltage_v());
    } else {
      loop_.on_wheel_setpoint(setpoint.header().stamp_ns(), setpoint.velocity_rad_s());
    }
  };
  const auto on_body = [this](const msg::BodyCommand& body) {
    loop_.on_body_command(body.header().stamp_ns(), convert::to_core(body));
  };
  msg::ReferencesAhead ahead;
  while (ahead_reader_.take(ahead)) {
    for (const msg::TickReference& tick : ahead.references()) {
      if (tick.is_body()) {
        on_body(tick.body());
      } else {
        on_setpoint(side_ == core::Side::left ? tick.left() : tick.right());
      }
    }
  }
  msg::WheelSetpoint setpoint;
  while (setpoint_reader_.take(setpoint)) on_setpoint(setpoint);
  msg::BodyCommand body;
  while (body_reader_.take(body)) on_body(body);
  msg::WheelState state;
  while (state_reader_.take(state)) loop_.on_state(convert::to_core(state));
}

void ControllerNode::publish_ready_commands() {
  // Not traced again: the trace holds each state's answer once.
  if (auto repeat = loop_.take_repeat()) {
    msg::WheelCommand out = convert::to_msg(*repeat, command_seq_++);
    command_writer_.write(out);
  }
  while (auto command = loop_.next_command()) {
    msg::WheelCommand out = convert::to_msg(*command, command_seq_++);
    command_writer_.write(out);
    trace_.row({static_cast<double>(command->state_seq), core::to_s(command->stamp_ns),
                command->reference_rad_s, command->measured_rad_s, command->voltage_v,
                static_cast<double>(command->reason)});
    const bool first = command_seq_ == 1;
    if (first) {
      log::info("wheel %s: first command answers state %llu (t=%.2f s)", core::name(side_),
                static_cast<unsigned long long>(command->state_seq), core::to_s(command->stamp_ns));
    }
    // The very first state can have no speed estimate: that is not a fault.
    if (!first && command->reason != core::CommandReason::control &&
        command->reason != core::CommandReason::no_reference && zero_log_.allow()) {
      log::warn("wheel %s: 0 V at t=%.2f s: %s", core::name(side_), core::to_s(command->stamp_ns),
                core::describe(command->reason));
    }
  }
}

}  // namespace ddsbot::controller
