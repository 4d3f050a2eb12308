#include "scenario_node.hpp"

#include <utility>

#include "ddsbot_node/convert.hpp"
#include "ddsbot_node/log.hpp"
#include "ddsbot_node/topics.hpp"
#include "ddsbot_core/stamp.hpp"

namespace ddsbot::scenario {

using core::Side;

ScenarioNode::ScenarioNode(std::vector<core::Segment> segments, std::int64_t period_ns, NodeIo& io)
    : schedule_(std::move(segments)),
      period_ns_(period_ns),
      // Best effort, as the control path's readers: a reliable reader here
      // cost the plant's writer acknowledgements and the scenario a
      // reliable protocol's wake-ups on every tick, a quarter of the
      // lockstep speed. A state lost on the wire is repaired by the plant's
      // re-send of the tick left unanswered (see react()).
      clock_reader_(io.reader<msg::WheelStatePubSubType>(topics::wheel_state(Side::left),
                                                         dds::Channel::latest)),
      body_writer_(io.writer<msg::BodyCommandPubSubType>(topics::kBodyCommand)) {
  for (Side side : core::kSides) {
    setpoint_writers_[side] = io.writer<msg::WheelSetpointPubSubType>(topics::wheel_setpoint(side));
  }
  log::info("scenario: %zu segment(s), %.2f s", schedule_.segments(), schedule_.duration_s());
}

Verdict ScenarioNode::start(Clock::time_point) {
  publish_for(0);
  return Verdict::carry_on();
}

Verdict ScenarioNode::react(Clock::time_point) {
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
  return Verdict::carry_on();
}

void ScenarioNode::publish_for(std::int64_t stamp_ns, bool announce) {
  const core::ScheduledReference ref = schedule_.at(core::to_s(stamp_ns));
  if (ref.is_body) {
    msg::BodyCommand command = convert::to_msg(ref.twist, seq_, stamp_ns);
    body_writer_.write(command);
  } else {
    for (Side side : core::kSides) {
      msg::WheelSetpoint setpoint =
          ref.is_voltage ? convert::voltage_setpoint_msg(ref.voltage_v, seq_, stamp_ns)
                         : convert::setpoint_msg(ref.wheel_rad_s, seq_, stamp_ns);
      setpoint_writers_[side].write(setpoint);
    }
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
}

}  // namespace ddsbot::scenario
