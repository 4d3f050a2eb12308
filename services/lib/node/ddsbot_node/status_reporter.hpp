// Publishes this service's ServiceStatus on each change and as a heartbeat.
#pragma once

#include <chrono>
#include <string>

#include "ddsbot_node/log.hpp"
#include "ddsbot_dds/participant.hpp"
#include "msg/StatusPubSubTypes.h"

namespace ddsbot {

class StatusReporter {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::seconds kPeriod{1};

  StatusReporter(dds::Participant& participant, std::string service);

  void report(msg::ServiceState state, const std::string& detail = "");
  // Re-sends the current state if a wall second has passed since the last one.
  void heartbeat();
  Clock::time_point next_due() const { return last_sent_ + kPeriod; }
  msg::ServiceState state() const { return status_.state(); }
  // Waits (bounded) until every matched reader has the latest state: the
  // last words of a process about to exit.
  void flush();

 private:
  void send();

  dds::Writer<msg::ServiceStatusPubSubType> writer_;
  msg::ServiceStatus status_;
  std::uint64_t seq_ = 0;
  Clock::time_point last_sent_{};
  log::Throttle failure_log_;
};

}  // namespace ddsbot
