// Topic names: the graph's wiring, written once.
#pragma once

#include <string>

#include "ddsbot_core/side.hpp"
#include "ddsbot_dds/qos.hpp"

namespace ddsbot::topics {

inline std::string wheel_state(core::Side side) {
  return std::string("ddsbot/wheel/") + core::name(side) + "/state";
}
inline std::string wheel_command(core::Side side) {
  return std::string("ddsbot/wheel/") + core::name(side) + "/command";
}
inline std::string wheel_setpoint(core::Side side) {
  return std::string("ddsbot/wheel/") + core::name(side) + "/setpoint";
}
inline const char* const kBodyCommand = "ddsbot/body/command";
inline const char* const kOdometry = "ddsbot/odometry";
// The launcher's copy of the last odometry, for a restarted estimator.
inline const char* const kOdometryResume = "ddsbot/odometry/resume";
inline const char* const kGroundTruth = "ddsbot/plant/ground_truth";
inline const char* const kStatus = "ddsbot/status";
// The ping-pong of `ddsbot bench`: the control path's channel, as a tick has.
inline const char* const kBenchPing = "ddsbot/bench/ping";
inline const char* const kBenchPong = "ddsbot/bench/pong";
inline const char* const kLinkHealth = "ddsbot/gateway/health";
// The clock's ticks in batches, for the launcher's summary (see Monitor.idl).
inline const char* const kTickDigest = "ddsbot/monitor/ticks";

// Readers and writers of a topic must agree on its channel (a reliable
// reader never matches a best-effort writer), so it is chosen here, once.
inline dds::Channel channel_of(const std::string& topic) {
  for (core::Side side : core::kSides) {
    if (topic == wheel_state(side) || topic == wheel_command(side) ||
        topic == wheel_setpoint(side)) {
      return dds::Channel::sample;
    }
  }
  if (topic == kBodyCommand || topic.rfind("ddsbot/bench/", 0) == 0) return dds::Channel::sample;
  return topic == kStatus ? dds::Channel::status : dds::Channel::stream;
}

}  // namespace ddsbot::topics
