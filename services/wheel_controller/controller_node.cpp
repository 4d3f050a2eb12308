#include "controller_node.hpp"

#include "ddsbot_common/convert.hpp"
#include "ddsbot_common/params.hpp"
#include "ddsbot_common/topics.hpp"
#include "ddsbot_core/stamp.hpp"

namespace ddsbot::controller {

ControllerNode::ControllerNode(const config::Config& config, core::Side side,
                               const std::string& name, dds::Participant& participant,
                               dds::ShutdownSignal& shutdown, const std::string& trace_path)
    : side_(side),
      loop_(params::wheel_loop(config, side), params::kinematics(config.robot),
            core::make_velocity_estimator(config.controller.velocity_estimator)),
      state_reader_(participant.make_reader<msg::WheelStatePubSubType>(topics::wheel_state(side),
                                                                       dds::Channel::stream)),
      setpoint_reader_(participant.make_reader<msg::WheelSetpointPubSubType>(
          topics::wheel_setpoint(side), dds::Channel::stream)),
      body_reader_(participant.make_reader<msg::BodyCommandPubSubType>(topics::kBodyCommand,
                                                                       dds::Channel::stream)),
      command_writer_(participant.make_writer<msg::WheelCommandPubSubType>(
          topics::wheel_command(side), dds::Channel::stream)),
      status_(participant, name),
      waiter_(shutdown) {
  status_.report(msg::SERVICE_STARTING);
  waiter_.attach(state_reader_.condition());
  waiter_.attach(setpoint_reader_.condition());
  waiter_.attach(body_reader_.condition());
  if (!trace_path.empty()) {
    trace_ = CsvTrace(trace_path, "state_seq,t_s,reference_rad_s,measured_rad_s,voltage_v,reason");
  }
}

int ControllerNode::run() {
  status_.report(msg::SERVICE_READY);
  for (;;) {
    if (waiter_.wait(std::chrono::milliseconds(500)) == dds::WaitResult::stop) break;
    drain_inputs();
    publish_ready_commands();
    status_.heartbeat();
  }
  status_.report(msg::SERVICE_STOPPING);
  return 0;
}

void ControllerNode::drain_inputs() {
  // References first: in lockstep the state they answer may be in this batch.
  msg::WheelSetpoint setpoint;
  while (setpoint_reader_.take(setpoint)) {
    loop_.on_wheel_setpoint(setpoint.header().stamp_ns(), setpoint.velocity_rad_s());
  }
  msg::BodyCommand body;
  while (body_reader_.take(body)) {
    loop_.on_body_command(body.header().stamp_ns(), convert::to_core(body));
  }
  msg::WheelState state;
  while (state_reader_.take(state)) loop_.on_state(convert::to_core(state));
}

void ControllerNode::publish_ready_commands() {
  while (auto command = loop_.next_command()) {
    msg::WheelCommand out = convert::to_msg(*command, command_seq_++);
    command_writer_.write(out);
    trace_.row({static_cast<double>(command->state_seq), core::to_s(command->stamp_ns),
                command->reference_rad_s, command->measured_rad_s, command->voltage_v,
                static_cast<double>(command->reason)});
    const bool first = command_seq_ == 1;
    if (first) {
      status_.report(msg::SERVICE_RUNNING);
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
