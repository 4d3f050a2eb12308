#include "teleop_node.hpp"

#include "ddsbot_node/convert.hpp"
#include "ddsbot_node/topics.hpp"
#include "terminal.hpp"

namespace ddsbot::teleop {

TeleopNode::TeleopNode(TeleopSteps steps, NodeIo& io)
    : steps_(steps),
      state_(io.reader<msg::WheelStatePubSubType>(topics::wheel_state(core::Side::left))),
      odometry_(io.reader<msg::OdometryEstimatePubSubType>(topics::kOdometry)),
      body_(io.writer<msg::BodyCommandPubSubType>(topics::kBodyCommand)) {
  if (io.context().describe_only) return;
  terminal_ = std::make_unique<Terminal>();
  terminal_->show(teleop_help());
}

TeleopNode::~TeleopNode() = default;

Verdict TeleopNode::start(Clock::time_point now) {
  next_publish_ = now;
  return react(now);
}

Verdict TeleopNode::react(Clock::time_point now) {
  msg::WheelState state;
  while (state_.take(state)) newest_stamp_ns_ = std::max(newest_stamp_ns_, state.header().stamp_ns());
  msg::OdometryEstimate estimate;
  while (odometry_.take(estimate)) {
    measured_linear_ = estimate.linear_m_s();
    measured_angular_ = estimate.angular_rad_s();
  }
  if (!next_publish_ || now < *next_publish_) return Verdict::carry_on();
  for (Key key : decode_keys(terminal_->read_available(), pending_)) {
    if (key == Key::quit) return Verdict::finished();
    twist_ = apply_key(twist_, key, steps_);
  }
  publish(twist_);
  terminal_->show(teleop_status(twist_, measured_linear_, measured_angular_,
                                static_cast<double>(newest_stamp_ns_) * 1e-9));
  // Every 50 ms from the start, late wake-ups not accumulating.
  while (*next_publish_ <= now) *next_publish_ += kPublishPeriod;
  return Verdict::carry_on();
}

void TeleopNode::publish(const TeleopTwist& twist) {
  msg::BodyCommand command =
      convert::to_msg(core::BodyTwist{twist.linear_m_s, twist.angular_rad_s}, seq_++, newest_stamp_ns_);
  body_.write(command);
}

void TeleopNode::shutdown() {
  if (terminal_) publish(TeleopTwist{});
  terminal_.reset();
}

}  // namespace ddsbot::teleop
