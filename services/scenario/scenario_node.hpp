// Plays the config's scenario. Its clock is the left wheel's state stream, so
// the schedule follows simulated (or hardware) time, never the wall clock. It
// publishes one tick ahead: on state k it sends the reference that takes effect
// at tick k+1 (stamped with that time), so in lockstep the controllers already
// hold it when state k+1 arrives, and the critical path is plant -> controller
// -> plant. The reference for tick 0 goes out at start.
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
  ScenarioNode(const config::Config& config, const std::string& name, dds::Participant& participant,
               dds::ShutdownSignal& shutdown);
  int run();

 private:
  void publish_for(std::int64_t stamp_ns);

  core::Schedule schedule_;
  std::int64_t period_ns_;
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
