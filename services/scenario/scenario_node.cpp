#include "scenario_node.hpp"

#include <algorithm>
#include <utility>

#include "ddsbot_node/convert.hpp"
#include "ddsbot_node/log.hpp"
#include "ddsbot_node/topics.hpp"
#include "ddsbot_core/stamp.hpp"

namespace ddsbot::scenario {

using core::Side;

ScenarioNode::ScenarioNode(const ScenarioParams& params, NodeIo& io)
    : schedule_(params.segments), period_ns_(params.period_ns), lockstep_(params.lockstep) {
  // In lockstep the per-tick topics' readers get the references ahead
  // instead; the recorder's batches still carry them on their own topics.
  const Delivery per_tick = lockstep_ ? Delivery::batches_only : Delivery::readers;
  body_writer_ = io.writer<msg::BodyCommandPubSubType>(topics::kBodyCommand, dds::Writers::shared,
                                                       dds::Channel::stream, per_tick);
  for (Side side : core::kSides) {
    setpoint_writers_[side] = io.writer<msg::WheelSetpointPubSubType>(
        topics::wheel_setpoint(side), dds::Writers::shared, dds::Channel::stream, per_tick);
  }
  if (lockstep_) {
    // Every digest: a lost one would leave the lead short until the next.
    digest_reader_ = io.reader<msg::TickDigestBatchPubSubType>(
        topics::kTickDigest, dds::Channel::stream, Match::before_ready);
    ahead_writer_ = io.writer<msg::ReferencesAheadPubSubType>(
        topics::kScenarioAhead, dds::Writers::shared, dds::Channel::batch);
  } else {
    // Best effort, as the control path's readers: a late state is worth
    // nothing, and a reliable reader would cost the gateway's or plant's
    // writer acknowledgements and the scenario a reliable protocol's
    // wake-ups on every tick.
    clock_reader_ = io.reader<msg::WheelStatePubSubType>(topics::wheel_state(Side::left),
                                                         dds::Channel::latest);
  }
  log::info("scenario: %zu segment(s), %.2f s", schedule_.segments(), schedule_.duration_s());
}

Verdict ScenarioNode::start(Clock::time_point) {
  if (lockstep_) {
    send_ahead_through(kAheadTicks - 1);
  } else {
    publish_for(0);
  }
  return Verdict::carry_on();
}

Verdict ScenarioNode::react(Clock::time_point) {
  if (lockstep_) {
    react_lockstep();
  } else {
    react_realtime();
  }
  return Verdict::carry_on();
}

void ScenarioNode::react_realtime() {
  msg::WheelState state;
  while (clock_reader_.take(state)) {
    const std::int64_t stamp_ns = state.header().stamp_ns();
    // The newest tick again is the plant's re-send of a tick left unanswered:
    // the setpoint for it may have been lost, so both go out again. So too
    // the first tick's, sent at start perhaps before the controllers matched.
    if (!last_clock_ns_ || stamp_ns == *last_clock_ns_) {
      publish_for(stamp_ns, false);
      publish_for(stamp_ns + period_ns_, false);
      last_clock_ns_ = stamp_ns;
      continue;
    }
    // An older one (history sent again after rediscovery) is no new tick.
    if (stamp_ns < *last_clock_ns_) continue;
    last_clock_ns_ = stamp_ns;
    publish_for(stamp_ns + period_ns_);
  }
}

void ScenarioNode::react_lockstep() {
  std::optional<std::uint64_t> newest;
  msg::TickDigestBatch batch;
  while (digest_reader_.take(batch)) {
    for (const msg::TickDigest& tick : batch.ticks()) {
      newest = std::max(newest.value_or(tick.seq()), tick.seq());
    }
  }
  if (!newest) return;
  // A restarted scenario learns from the digests' history where the clock
  // is: the ticks before the newest were answered, so it starts there.
  next_ahead_tick_ = std::max(next_ahead_tick_, *newest);
  send_ahead_through(*newest + kAheadTicks);
}

void ScenarioNode::send_ahead_through(std::uint64_t last_tick) {
  for (; next_ahead_tick_ <= last_tick; ++next_ahead_tick_) {
    // On the per-tick topics too (there only into the recorder's batches).
    ahead_.references().push_back(
        publish_for(static_cast<std::int64_t>(next_ahead_tick_) * period_ns_));
  }
  if (ahead_.references().empty()) return;
  ahead_.header().seq(ahead_seq_++);
  ahead_.header().stamp_ns(static_cast<std::int64_t>(last_tick) * period_ns_);
  ahead_writer_.write(ahead_);
  ahead_.references().clear();
}

msg::TickReference ScenarioNode::publish_for(std::int64_t stamp_ns, bool announce) {
  const core::ScheduledReference ref = schedule_.at(core::to_s(stamp_ns));
  msg::TickReference tick;
  tick.is_body(ref.is_body);
  if (ref.is_body) {
    tick.body(convert::to_msg(ref.twist, seq_, stamp_ns));
    body_writer_.write(tick.body());
  } else {
    tick.left(ref.is_voltage ? convert::voltage_setpoint_msg(ref.voltage_v, seq_, stamp_ns)
                             : convert::setpoint_msg(ref.wheel_rad_s, seq_, stamp_ns));
    tick.right(tick.left());
    setpoint_writers_[Side::left].write(tick.left());
    setpoint_writers_[Side::right].write(tick.right());
  }
  ++seq_;
  if (announce && ref.segment_index != segment_) {
    segment_ = ref.segment_index;
    if (segment_ >= 0) {
      log::info("t=%.2f s: segment %d", core::to_s(stamp_ns), segment_ + 1);
    } else {
      log::info("t=%.2f s: scenario over, holding still", core::to_s(stamp_ns));
    }
  }
  return tick;
}

}  // namespace ddsbot::scenario
