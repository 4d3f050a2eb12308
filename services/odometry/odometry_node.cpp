#include "odometry_node.hpp"

#include "ddsbot_common/convert.hpp"
#include "ddsbot_common/params.hpp"
#include "ddsbot_common/topics.hpp"
#include "ddsbot_core/stamp.hpp"

namespace ddsbot::odometry {

using core::Side;

OdometryNode::OdometryNode(const config::Config& config, const std::string& name,
                           dds::Participant& participant, dds::ShutdownSignal& shutdown,
                           const std::string& trace_path)
    : odometry_(params::odometry(config)),
      odometry_writer_(
          participant.make_writer<msg::Pose2DPubSubType>(topics::kOdometry, dds::Channel::stream)),
      status_(participant, name),
      waiter_(shutdown) {
  status_.report(msg::SERVICE_STARTING);
  for (Side side : core::kSides) {
    state_readers_[side] = participant.make_reader<msg::WheelStatePubSubType>(
        topics::wheel_state(side), dds::Channel::stream);
    waiter_.attach(state_readers_[side].condition());
  }
  if (!trace_path.empty()) {
    trace_ = CsvTrace(trace_path, "seq,t_s,x_m,y_m,phi_rad,linear_m_s,angular_rad_s");
  }
}

int OdometryNode::run() {
  status_.report(msg::SERVICE_READY);
  msg::WheelState state;
  for (;;) {
    if (waiter_.wait(std::chrono::milliseconds(500)) == dds::WaitResult::stop) break;
    for (Side side : core::kSides) {
      while (state_readers_[side].take(state)) {
        pairer_.offer(side, state.header().seq(),
                      Counts{state.counts(), state.header().stamp_ns()});
      }
    }
    process_pairs();
    status_.heartbeat();
  }
  status_.report(msg::SERVICE_STOPPING);
  return 0;
}

void OdometryNode::process_pairs() {
  while (auto pair = pairer_.next()) {
    const std::int64_t stamp_ns = pair->left.stamp_ns;
    const double dt_s = last_stamp_ns_ ? core::to_s(stamp_ns - *last_stamp_ns_) : 0.0;
    last_stamp_ns_ = stamp_ns;
    odometry_.update(pair->left.counts, pair->right.counts, dt_s);
    const core::Pose2D& pose = odometry_.pose();
    msg::Pose2D out = convert::to_msg(pose, odometry_.linear_m_s(), odometry_.angular_rad_s(),
                                      pair->seq, stamp_ns);
    odometry_writer_.write(out);
    trace_.row({static_cast<double>(pair->seq), core::to_s(stamp_ns), pose.x_m, pose.y_m,
                pose.phi_rad, odometry_.linear_m_s(), odometry_.angular_rad_s()});
    if (!running_reported_) {
      running_reported_ = true;
      status_.report(msg::SERVICE_RUNNING);
    }
  }
}

}  // namespace ddsbot::odometry
