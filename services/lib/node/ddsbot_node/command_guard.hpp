// The wheel-command reader of whatever drives the motors (the plant, the
// serial gateway): only the graph's own writers of that wheel's commands may
// write it (wheel_command_writers). Another writer in the run fails it, named,
// and none of its commands is applied (dds::WriterWatch).
#pragma once

#include <set>
#include <string>

#include "ddsbot_core/side.hpp"
#include "ddsbot_node/log.hpp"
#include "ddsbot_node/node_io.hpp"
#include "ddsbot_node/service_roster.hpp"
#include "ddsbot_node/topics.hpp"
#include "msg/WheelPubSubTypes.h"

namespace ddsbot {

inline Input<msg::WheelCommandPubSubType> guarded_command_reader(
    NodeIo& io, core::Side side, const std::set<std::string>& writers) {
  const std::string topic = topics::wheel_command(side);
  if (!writers.empty()) {
    return io.guarded_reader<msg::WheelCommandPubSubType>(topic, writers, dds::Channel::latest);
  }
  // A graph with no controller of this wheel is driven by a program of the
  // user's own, which the config does not say: nothing to guard it by.
  if (!io.context().run_id.empty() && !io.context().describe_only) {
    log::warn("no %s in this graph controls the %s wheel: its commands are not guarded",
              kWheelControllerProgram, core::name(side));
  }
  return io.reader<msg::WheelCommandPubSubType>(topic, dds::Channel::latest);
}

}  // namespace ddsbot
