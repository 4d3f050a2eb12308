#include "ros2_node.hpp"

#include "ddsbot_core/stamp.hpp"
#include "ddsbot_node/convert.hpp"
#include "ddsbot_node/log.hpp"
#include "ddsbot_node/topics.hpp"

namespace ddsbot::ros2 {

namespace {

// How many wheel-state stamps are remembered for the latency trace: the
// estimate of a tick comes a tick or so after its state.
constexpr std::size_t kWrittenStampsKept = 256;

std::int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

Ros2Node::Ros2Node(const Ros2NodeParams& params, NodeIo& io, std::unique_ptr<Ros2Link> link)
    : params_(params),
      names_(params.ros2, params.robot_name),
      covariance_(params.robot, params.robot.sample_period_s),
      link_(std::move(link)),
      // The states best effort too (see the odometry's reader below).
      state_readers_{io.reader<msg::WheelStatePubSubType>(topics::wheel_state(core::Side::left),
                                                          dds::Channel::latest),
                     io.reader<msg::WheelStatePubSubType>(topics::wheel_state(core::Side::right),
                                                          dds::Channel::latest)},
      // Best effort, as the control path reads (dds::Channel::latest): the
      // graph's writers then keep no acknowledgement state for this reader,
      // which cost 8 % of the lockstep speed measured (docs/performance.md);
      // a sample lost on the loopback is one ROS 2 does not see.
      odometry_reader_(
          io.reader<msg::OdometryEstimatePubSubType>(topics::kOdometry, dds::Channel::latest)),
      status_reader_(io.reader<msg::ServiceStatusPubSubType>(topics::kStatus, dds::Channel::status)),
      body_writer_(io.writer<msg::BodyCommandPubSubType>(topics::kBodyCommand)),
      // Per odometry sample: when its tick's left wheel state was written,
      // and when it went out on ROS 2's odom (wall clock, ns): the latency
      // from the state to ROS 2 (scripts/bench-ros2.sh).
      trace_(io.trace("stamp_ns,odometry_seq,state_written_ns,odom_written_ns")) {
  if (params.hardware) link_reader_ = io.reader<msg::LinkHealthPubSubType>(topics::kLinkHealth);
}

Verdict Ros2Node::start(Clock::time_point now) {
  if (link_) {
    TfMessage mounts = wheel_mounts(params_.robot, names_.frames());
    link_->write_tf_static(mounts);
  }
  return react(now);
}

Verdict Ros2Node::react(Clock::time_point now) {
  take_wheel_states();
  take_odometry();
  take_statuses(now);
  publish_diagnostics(now);
  take_cmd_vel();
  return Verdict::carry_on();
}

void Ros2Node::take_wheel_states() {
  for (core::Side side : core::kSides) {
    msg::WheelState state;
    std::int64_t written_ns = 0;
    while (state_readers_[side].take(state, &written_ns)) {
      newest_stamp_ns_ = std::max(newest_stamp_ns_, state.header().stamp_ns());
      pairer_.offer(side, state.header().seq(), state);
      if (side == core::Side::left) {
        left_written_ns_[state.header().stamp_ns()] = written_ns;
        while (left_written_ns_.size() > kWrittenStampsKept) {
          left_written_ns_.erase(left_written_ns_.begin());
        }
      }
    }
  }
  while (auto pair = pairer_.next()) {
    JointState joints = joint_state(pair->left, pair->right, "");
    if (link_) link_->write_joint_state(joints);
    ++joint_states_sent_;
  }
}

void Ros2Node::take_odometry() {
  msg::OdometryEstimate estimate;
  while (odometry_reader_.take(estimate)) {
    Odometry odometry = to_odometry(estimate, names_.frames(), covariance_);
    if (link_) {
      link_->write_odometry(odometry);
      if (params_.ros2.publish_tf) {
        TfMessage transform = odom_transform(estimate, names_.frames());
        link_->write_tf(transform);
      }
    }
    ++odometry_sent_;
    const auto written = left_written_ns_.find(estimate.header().stamp_ns());
    // Wall times as doubles: to 256 ns, enough for a latency in microseconds.
    trace_.row({static_cast<double>(estimate.header().stamp_ns()),
                static_cast<double>(estimate.header().seq()),
                written == left_written_ns_.end() ? 0.0 : static_cast<double>(written->second),
                static_cast<double>(wall_ns())});
  }
}

void Ros2Node::take_statuses(Clock::time_point now) {
  msg::ServiceStatus status;
  while (status_reader_.take(status)) {
    Health& health = services_[status.service()];
    health.said = {status.service(), status.state(), status.detail(), false};
    health.heard = now;
  }
  msg::LinkHealth link;
  while (link_reader_.take(link)) link_health_ = link;
}

// Every ros2.diagnostics_period_s of message time, from the first state on.
void Ros2Node::publish_diagnostics(Clock::time_point now) {
  if (newest_stamp_ns_ == 0 && !next_diagnostics_ns_) return;
  if (!next_diagnostics_ns_) next_diagnostics_ns_ = newest_stamp_ns_;
  if (newest_stamp_ns_ < *next_diagnostics_ns_) return;
  const std::int64_t period_ns = core::to_ns(params_.ros2.diagnostics_period_s);
  while (*next_diagnostics_ns_ <= newest_stamp_ns_) *next_diagnostics_ns_ += period_ns;
  DiagnosticArray array;
  array.header().stamp(ros_time(newest_stamp_ns_));
  for (auto& [name, health] : services_) {
    ServiceHealth said = health.said;
    said.stale = now - health.heard > kStatusStaleAfter;
    array.status().push_back(service_diagnostic(said, params_.robot_name));
  }
  if (link_health_) array.status().push_back(link_diagnostic(*link_health_, params_.robot_name));
  if (link_) link_->write_diagnostics(array);
  ++diagnostics_sent_;
}

void Ros2Node::take_cmd_vel() {
  if (!link_) return;
  for (const Twist& twist : link_->take_cmd_vel()) {
    ++cmd_vel_taken_;
    const std::optional<CmdVel> cmd = from_twist(twist);
    if (!cmd) {
      // Garbled: stop rather than keep the last command.
      ++cmd_vel_refused_;
      write_body(core::BodyTwist{});
      continue;
    }
    if (cmd->other_axes) ++cmd_vel_other_axes_;
    write_body(cmd->twist);
    driven_ = true;
  }
}

void Ros2Node::write_body(const core::BodyTwist& twist) {
  msg::BodyCommand command = convert::to_msg(twist, body_seq_++, newest_stamp_ns_);
  body_writer_.write(command);
}

void Ros2Node::shutdown() {
  if (driven_) write_body(core::BodyTwist{});
}

std::vector<std::string> Ros2Node::report() const {
  std::vector<std::string> lines;
  lines.push_back("ROS 2 on domain " + std::to_string(params_.ros2.domain_id) + ", namespace " +
                  names_.ros_namespace() + ": " + std::to_string(odometry_sent_) + " odom, " +
                  std::to_string(joint_states_sent_) + " joint_states, " +
                  std::to_string(diagnostics_sent_) + " diagnostics; " +
                  std::to_string(cmd_vel_taken_) + " cmd_vel taken");
  if (cmd_vel_refused_ > 0) {
    lines.push_back(std::to_string(cmd_vel_refused_) +
                    " cmd_vel with a component not finite: each stopped the robot");
  }
  if (cmd_vel_other_axes_ > 0) {
    lines.push_back(std::to_string(cmd_vel_other_axes_) +
                    " cmd_vel asked for motion a differential drive cannot make (linear.y, "
                    "linear.z, angular.x or angular.y not 0): only linear.x and angular.z were "
                    "driven");
  }
  return lines;
}

}  // namespace ddsbot::ros2
