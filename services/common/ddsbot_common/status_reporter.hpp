// Publishes this service's ServiceStatus on each change and as a heartbeat.
#pragma once

#include <chrono>
#include <string>

#include "ddsbot_dds/participant.hpp"
#include "msg/StatusPubSubTypes.h"

namespace ddsbot {

class StatusReporter {
 public:
  StatusReporter(dds::Participant& participant, std::string service);

  void report(msg::ServiceState state, const std::string& detail = "");
  // Re-sends the current state if a wall second has passed since the last one.
  void heartbeat();

 private:
  void send();

  dds::Writer<msg::ServiceStatusPubSubType> writer_;
  msg::ServiceStatus status_;
  std::uint64_t seq_ = 0;
  std::chrono::steady_clock::time_point last_sent_{};
};

}  // namespace ddsbot
