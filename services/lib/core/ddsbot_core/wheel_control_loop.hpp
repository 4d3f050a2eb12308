// One wheel's controller, framework-free: wheel states and references in,
// voltage commands out. Any doubt (no speed estimate, no or stale reference)
// commands 0 V, never the last value.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>

#include "ddsbot_core/reference_tracker.hpp"
#include "ddsbot_core/twist_limiter.hpp"
#include "ddsbot_core/robot.hpp"
#include "ddsbot_core/stamp.hpp"
#include "ddsbot_core/velocity_controller.hpp"
#include "ddsbot_core/velocity_estimator.hpp"
#include "ddsbot_core/wheel_sample.hpp"

namespace ddsbot::core {

enum class CommandReason { control, open_loop, no_velocity, no_reference, stale_reference };
const char* describe(CommandReason reason);

struct VoltageCommand {
  std::uint64_t state_seq = 0;
  std::int64_t stamp_ns = 0;  // the answered state's stamp
  double voltage_v = 0.0;
  CommandReason reason = CommandReason::control;
  double reference_rad_s = 0.0;
  double measured_rad_s = 0.0;
};

// The config's controller section, shared by both wheels.
struct ControllerSettings {
  double kp_v_s_per_rad{};
  double ki_v_per_rad{};
  bool feedforward{};  // add u_ff = setpoint/K
  double setpoint_timeout_s{};
  ReferenceSource setpoint_source{};
  VelocityEstimatorKind velocity_estimator{};
  TwistLimits limits;  // on every body command, whatever its source
};

struct WheelControlLoopParams {
  Side side = Side::left;
  ReferenceSource source = ReferenceSource::any;
  double reference_timeout_s{};
  VelocityControllerParams controller;
  TwistLimits limits;
  // Lockstep: answer a state only once the reference stamped exactly at it
  // has arrived, so the outcome depends neither on which message won the
  // race nor on a lost one (a later reference alone would hide the loss).
  bool wait_for_reference = false;
};

// One wheel's loop on this robot: saturation at the battery voltage, and
// feedforward 1/K of that wheel's motor when asked for.
WheelControlLoopParams wheel_loop_params(const RobotParams& robot,
                                         const ControllerSettings& settings, Side side,
                                         bool wait_for_reference);

class WheelControlLoop {
 public:
  WheelControlLoop(const WheelControlLoopParams& params, const DiffDriveKinematics& kinematics,
                   std::unique_ptr<VelocityEstimator> estimator);

  // States in sequence order; a replayed one is ignored, except the newest
  // one again once it was answered: that answer was lost, and is repeated.
  void on_state(const WheelStateSample& state);
  void on_wheel_setpoint(std::int64_t stamp_ns, double velocity_rad_s);
  void on_wheel_voltage(std::int64_t stamp_ns, double voltage_v);
  void on_body_command(std::int64_t stamp_ns, const BodyTwist& twist);
  // Live tuning: the gains, the setpoint timeout and the limits of
  // `settings` apply from the first state stamped at or after `from_stamp_ns`.
  void on_settings_change(std::int64_t from_stamp_ns, const ControllerSettings& settings);

  // The next command that can be computed, in state order.
  std::optional<VoltageCommand> next_command();
  // The last command again, once, if its state came again (see on_state).
  std::optional<VoltageCommand> take_repeat();
  std::size_t pending_states() const { return pending_.size(); }

 private:
  VoltageCommand compute(const WheelStateSample& state);
  void apply_due_settings(std::int64_t stamp_ns);

  static constexpr std::size_t kMaxPending = 1024;

  WheelControlLoopParams params_;
  ReferenceTracker reference_;
  DiffDriveKinematics kinematics_;
  TwistLimiter limiter_;
  VelocityController controller_;
  std::unique_ptr<VelocityEstimator> estimator_;
  std::deque<WheelStateSample> pending_;
  std::optional<std::uint64_t> newest_seq_;
  std::optional<VoltageCommand> last_command_;
  bool repeat_ = false;
  StampInterval interval_;
  std::deque<std::pair<std::int64_t, ControllerSettings>> settings_due_;  // by stamp
};

}  // namespace ddsbot::core
