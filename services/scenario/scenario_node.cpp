#include "scenario_node.hpp"

#include <cmath>

#include "ddsbot_common/convert.hpp"
#include "ddsbot_common/log.hpp"
#include "ddsbot_common/params.hpp"
#include "ddsbot_common/topics.hpp"
#include "ddsbot_core/stamp.hpp"

namespace ddsbot::scenario {

using core::Side;

ScenarioNode::ScenarioNode(const config::Config& config, const std::string& name,
                           dds::Participant& participant, dds::ShutdownSignal& shutdown)
    : schedule_(params::segments(config.scenario)),
      period_ns_(core::to_ns(config.robot.sample_period_s)),
      clock_reader_(participant.make_reader<msg::WheelStatePubSubType>(
          topics::wheel_state(Side::left), dds::Channel::stream)),
      body_writer_(participant.make_writer<msg::BodyCommandPubSubType>(topics::kBodyCommand,
                                                                       dds::Channel::stream)),
      status_(participant, name),
      waiter_(shutdown) {
  status_.report(msg::SERVICE_STARTING);
  for (Side side : core::kSides) {
    setpoint_writers_[side] = participant.make_writer<msg::WheelSetpointPubSubType>(
        topics::wheel_setpoint(side), dds::Channel::stream);
  }
  waiter_.attach(clock_reader_.condition());
  log::info("scenario: %zu segment(s), %.2f s", config.scenario.segments.size(),
            schedule_.duration_s());
}

int ScenarioNode::run() {
  publish_for(0);
  status_.report(msg::SERVICE_READY);
  msg::WheelState state;
  for (;;) {
    if (waiter_.wait(std::chrono::milliseconds(500)) == dds::WaitResult::stop) break;
    while (clock_reader_.take(state)) publish_for(state.header().stamp_ns() + period_ns_);
    status_.heartbeat();
  }
  status_.report(msg::SERVICE_STOPPING);
  return 0;
}

void ScenarioNode::publish_for(std::int64_t stamp_ns) {
  const core::ScheduledReference ref = schedule_.at(core::to_s(stamp_ns));
  if (ref.is_body) {
    msg::BodyCommand command = convert::to_msg(ref.twist, seq_, stamp_ns);
    body_writer_.write(command);
  } else {
    for (Side side : core::kSides) {
      msg::WheelSetpoint setpoint = convert::setpoint_msg(ref.wheel_rad_s, seq_, stamp_ns);
      setpoint_writers_[side].write(setpoint);
    }
  }
  ++seq_;
  if (ref.segment_index != segment_) {
    segment_ = ref.segment_index;
    if (segment_ >= 0) {
      log::info("t=%.2f s: segment %d", core::to_s(stamp_ns), segment_ + 1);
    } else {
      log::info("t=%.2f s: scenario over, holding still", core::to_s(stamp_ns));
    }
  }
  if (!running_reported_) {
    running_reported_ = true;
    status_.report(msg::SERVICE_RUNNING);
  }
}

}  // namespace ddsbot::scenario
