#include "ddsbot_core/wheel_control_loop.hpp"

#include <algorithm>
#include <iterator>
#include <utility>

namespace ddsbot::core {

const char* describe(CommandReason reason) {
  switch (reason) {
    case CommandReason::control:
      return "control";
    case CommandReason::open_loop:
      return "open-loop voltage";
    case CommandReason::no_velocity:
      return "no velocity estimate (missing state)";
    case CommandReason::no_reference:
      return "no setpoint yet";
    case CommandReason::stale_reference:
      return "setpoint timed out";
  }
  return "?";
}

WheelControlLoopParams wheel_loop_params(const RobotParams& robot,
                                         const ControllerSettings& settings, Side side,
                                         bool wait_for_reference) {
  WheelControlLoopParams p;
  p.side = side;
  p.source = settings.setpoint_source;
  p.reference_timeout_s = settings.setpoint_timeout_s;
  p.controller.kp_v_s_per_rad = settings.kp_v_s_per_rad;
  p.controller.ki_v_per_rad = settings.ki_v_per_rad;
  p.controller.feedforward_v_s_per_rad =
      settings.feedforward ? feedforward_v_s_per_rad(robot.motors[side]) : 0.0;
  p.controller.limit_v = robot.pwm.battery_v;
  p.wait_for_reference = wait_for_reference;
  p.limits = settings.limits;
  return p;
}

WheelControlLoop::WheelControlLoop(const WheelControlLoopParams& params,
                                   const DiffDriveKinematics& kinematics,
                                   std::unique_ptr<VelocityEstimator> estimator)
    : params_(params),
      reference_(params.side, kinematics, params.source, params.reference_timeout_s),
      kinematics_(kinematics),
      limiter_(params.limits),
      controller_(params.controller),
      estimator_(std::move(estimator)) {}

void WheelControlLoop::on_state(const WheelStateSample& state) {
  // A state at or before the newest one is a replay (a writer's history sent
  // again after rediscovery, or a re-send): computing it twice would corrupt
  // the estimate. The newest one again, already answered, asks for the
  // answer again: the first was lost.
  if (newest_seq_ && state.seq <= *newest_seq_) {
    if (last_command_ && last_command_->state_seq == state.seq) repeat_ = true;
    return;
  }
  newest_seq_ = state.seq;
  if (pending_.size() >= kMaxPending) pending_.pop_front();
  pending_.push_back(state);
}

void WheelControlLoop::on_wheel_setpoint(std::int64_t stamp_ns, double velocity_rad_s) {
  reference_.on_wheel_setpoint(stamp_ns, velocity_rad_s);
}

void WheelControlLoop::on_wheel_voltage(std::int64_t stamp_ns, double voltage_v) {
  reference_.on_wheel_voltage(stamp_ns, voltage_v);
}

void WheelControlLoop::on_body_command(std::int64_t stamp_ns, const BodyTwist& twist) {
  reference_.on_body_command(stamp_ns, twist);
}

void WheelControlLoop::on_settings_change(std::int64_t from_stamp_ns,
                                          const ControllerSettings& settings) {
  auto it = settings_due_.end();
  while (it != settings_due_.begin() && std::prev(it)->first > from_stamp_ns) --it;
  settings_due_.insert(it, {from_stamp_ns, settings});
}

void WheelControlLoop::apply_due_settings(std::int64_t stamp_ns) {
  while (!settings_due_.empty() && settings_due_.front().first <= stamp_ns) {
    const ControllerSettings& s = settings_due_.front().second;
    controller_.retune(s.kp_v_s_per_rad, s.ki_v_per_rad);
    reference_.set_timeout(s.setpoint_timeout_s);
    limiter_.set_limits(s.limits);
    settings_due_.pop_front();
  }
}

std::optional<VoltageCommand> WheelControlLoop::next_command() {
  if (pending_.empty()) return std::nullopt;
  const WheelStateSample state = pending_.front();
  if (params_.wait_for_reference) {
    if (!reference_.has_stamp(state.stamp_ns)) return std::nullopt;
  }
  pending_.pop_front();
  last_command_ = compute(state);
  repeat_ = false;
  return last_command_;
}

std::optional<VoltageCommand> WheelControlLoop::take_repeat() {
  if (!repeat_) return std::nullopt;
  repeat_ = false;
  return last_command_;
}

VoltageCommand WheelControlLoop::compute(const WheelStateSample& state) {
  VoltageCommand command;
  command.state_seq = state.seq;
  command.stamp_ns = state.stamp_ns;

  apply_due_settings(state.stamp_ns);
  const std::optional<double> measured = estimator_->update(state);
  const double dt_s = interval_.advance(state.stamp_ns).value_or(0.0);
  Reference reference = reference_.at(state.stamp_ns);
  if (reference.status == ReferenceStatus::ok && reference.from_body && limiter_.active()) {
    // Both wheels' loops step the same limiter on the same stamps and body
    // commands, so they limit the body's motion alike.
    const BodyTwist limited = limiter_.step(reference.body, dt_s);
    reference.velocity_rad_s = kinematics_.wheel_speed_rad_s(params_.side, limited);
  } else {
    limiter_.reset();
  }

  if (reference.status != ReferenceStatus::ok) {
    // Without a valid goal the integrator's memory is meaningless.
    controller_.reset();
    command.reason = reference.status == ReferenceStatus::none ? CommandReason::no_reference
                                                               : CommandReason::stale_reference;
    return command;
  }
  if (reference.open_loop) {
    // An experiment drives the motor itself; the loop's memory would be stale
    // when it closes again. The estimate is still passed on for the record.
    controller_.reset();
    command.measured_rad_s = measured.value_or(0.0);
    command.voltage_v =
        std::clamp(reference.voltage_v, -params_.controller.limit_v, params_.controller.limit_v);
    command.reason = CommandReason::open_loop;
    return command;
  }
  command.reference_rad_s = reference.velocity_rad_s;
  if (!measured) {
    command.reason = CommandReason::no_velocity;
    return command;
  }
  command.measured_rad_s = *measured;
  command.voltage_v = controller_.update(reference.velocity_rad_s, *measured, dt_s);
  command.reason = CommandReason::control;
  return command;
}

}  // namespace ddsbot::core
