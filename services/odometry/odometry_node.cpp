#include "odometry_node.hpp"

#include "ddsbot_node/convert.hpp"
#include "ddsbot_node/topics.hpp"

namespace ddsbot::odometry {

using core::Side;

namespace {
// The launcher writes the last estimate before it starts the new process, so
// it is there at once; this only bounds a launcher that had none to give.
constexpr auto kResumeWait = std::chrono::seconds(1);
}  // namespace

OdometryNode::OdometryNode(const OdometryParams& params, NodeIo& io)
    : odometry_(params.robot, params.method),
      odometry_writer_(io.writer<msg::OdometryEstimatePubSubType>(topics::kOdometry)),
      monitor_writer_(io.writer<msg::OdometryEstimatePubSubType>(topics::kMonitorOdometry)),
      trace_(io.trace("seq,t_s,x_m,y_m,phi_rad,linear_m_s,angular_rad_s")) {
  if (params.from_tick_digests) {
    digest_reader_ = io.reader<msg::TickDigestBatchPubSubType>(
        topics::kTickDigest, dds::Channel::stream, Match::before_ready);
  } else {
    for (Side side : core::kSides) {
      state_readers_[side] = io.reader<msg::WheelStatePubSubType>(
          topics::wheel_state(side), dds::Channel::stream, Match::before_ready);
    }
  }
  if (io.context().restart > 0) {
    resume_reader_ = io.reader<msg::OdometryEstimatePubSubType>(topics::kOdometryResume);
    resume_deadline_ = Clock::now() + kResumeWait;
  }
}

bool OdometryNode::ready() {
  if (!resume_deadline_) return true;
  msg::OdometryEstimate estimate;
  bool found = false;
  while (resume_reader_.take(estimate)) found = true;  // the newest one counts
  if (found) {
    resume_from(estimate);
  } else if (Clock::now() >= *resume_deadline_) {
    log::warn("restarted, but no earlier estimate to resume from: starting again at pose 0");
  } else {
    return false;
  }
  resume_deadline_.reset();
  return true;
}

std::optional<Node::Clock::time_point> OdometryNode::deadline() const { return resume_deadline_; }

void OdometryNode::resume_from(const msg::OdometryEstimate& estimate) {
  const std::uint64_t seq = estimate.header().seq();
  odometry_.resume(convert::to_core(estimate), estimate.left_counts(), estimate.right_counts());
  pairer_.resume_after(seq);
  interval_.advance(estimate.header().stamp_ns());
  last_seq_ = seq;
  log::info("restarted: resuming from the estimate of tick %llu (x %.4f m, y %.4f m, phi %.5f rad)",
            static_cast<unsigned long long>(seq), estimate.x_m(), estimate.y_m(),
            estimate.phi_rad());
}

Verdict OdometryNode::react(Clock::time_point) {
  msg::WheelState state;
  for (Side side : core::kSides) {
    while (state_readers_[side].take(state)) {
      pairer_.offer(side, state.header().seq(), Counts{state.counts(), state.header().stamp_ns()});
    }
  }
  msg::TickDigestBatch batch;
  while (digest_reader_.take(batch)) {
    for (const msg::TickDigest& tick : batch.ticks()) {
      pairer_.offer(Side::left, tick.seq(), Counts{tick.left_counts(), tick.stamp_ns()});
      pairer_.offer(Side::right, tick.seq(), Counts{tick.right_counts(), tick.stamp_ns()});
    }
  }
  process_pairs();
  return Verdict::carry_on();
}

void OdometryNode::process_pairs() {
  std::optional<msg::OdometryEstimate> newest;
  while (auto pair = pairer_.next()) {
    if (last_seq_ && pair->seq > *last_seq_ + 1 && gap_log_.allow()) {
      // Counts are absolute, so no distance is lost; only the path's shape
      // over the gap is, which is integrated as one step.
      log::warn("ticks %llu..%llu were not received: their motion is integrated as one step",
                static_cast<unsigned long long>(*last_seq_ + 1),
                static_cast<unsigned long long>(pair->seq - 1));
    }
    last_seq_ = pair->seq;
    const std::int64_t stamp_ns = pair->left.stamp_ns;
    const double dt_s = interval_.advance(stamp_ns).value_or(0.0);
    odometry_.update(pair->left.counts, pair->right.counts, dt_s);
    msg::OdometryEstimate out = convert::to_msg(odometry_, pair->seq, stamp_ns);
    odometry_writer_.write(out);
    const core::Pose2D& pose = odometry_.pose();
    trace_.row({static_cast<double>(pair->seq), core::to_s(stamp_ns), pose.x_m, pose.y_m,
                pose.phi_rad, odometry_.linear_m_s(), odometry_.angular_rad_s()});
    newest = std::move(out);
  }
  if (newest) monitor_writer_.write(*newest);
}

}  // namespace ddsbot::odometry
