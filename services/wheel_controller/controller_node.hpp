// One wheel's velocity controller: event-driven on that wheel's state.
#pragma once

#include <string>

#include "config/config.hpp"
#include "ddsbot_common/csv_trace.hpp"
#include "ddsbot_common/log.hpp"
#include "ddsbot_common/status_reporter.hpp"
#include "ddsbot_core/wheel_control_loop.hpp"
#include "ddsbot_dds/participant.hpp"
#include "ddsbot_dds/waiter.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"

namespace ddsbot::controller {

class ControllerNode {
 public:
  ControllerNode(const config::Config& config, core::Side side, const std::string& name,
                 dds::Participant& participant, dds::ShutdownSignal& shutdown,
                 const std::string& trace_path);
  int run();

 private:
  void drain_inputs();
  void publish_ready_commands();

  core::Side side_;
  core::WheelControlLoop loop_;
  dds::Reader<msg::WheelStatePubSubType> state_reader_;
  dds::Reader<msg::WheelSetpointPubSubType> setpoint_reader_;
  dds::Reader<msg::BodyCommandPubSubType> body_reader_;
  dds::Writer<msg::WheelCommandPubSubType> command_writer_;
  StatusReporter status_;
  dds::Waiter waiter_;
  CsvTrace trace_;
  std::uint64_t command_seq_ = 0;
  log::Throttle zero_log_;
};

}  // namespace ddsbot::controller
