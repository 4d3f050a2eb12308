// Plays the config's scenario. Its clock is the left wheel's state stream: for
// every state it publishes the reference stamped with that state's time, so the
// schedule follows simulated (or hardware) time, never the wall clock.
#pragma once

#include <string>

#include "config/config.hpp"
#include "ddsbot_common/status_reporter.hpp"
#include "ddsbot_core/schedule.hpp"
#include "ddsbot_dds/participant.hpp"
#include "ddsbot_dds/waiter.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"

namespace ddsbot::scenario {

class ScenarioNode {
 public:
  ScenarioNode(const config::Config& config, const std::string& name,
               dds::Participant& participant, dds::ShutdownSignal& shutdown);
  int run();

 private:
  void publish_for(std::int64_t stamp_ns);

  core::Schedule schedule_;
  dds::Reader<msg::WheelStatePubSubType> clock_reader_;
  core::PerWheel<dds::Writer<msg::WheelSetpointPubSubType>> setpoint_writers_;
  dds::Writer<msg::BodyCommandPubSubType> body_writer_;
  StatusReporter status_;
  dds::Waiter waiter_;
  std::uint64_t seq_ = 0;
  int segment_ = -2;
  bool running_reported_ = false;
};

}  // namespace ddsbot::scenario
