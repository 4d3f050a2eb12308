#include "ddsbot_node/status_reporter.hpp"

#include <utility>

#include "ddsbot_node/clock.hpp"
#include "ddsbot_node/topics.hpp"

namespace ddsbot {

StatusReporter::StatusReporter(dds::Participant& participant, std::string service)
    : writer_(participant.make_writer<msg::ServiceStatusPubSubType>(topics::kStatus,
                                                                    dds::Channel::status)) {
  status_.service(std::move(service));
}

void StatusReporter::report(msg::ServiceState state, const std::string& detail) {
  status_.state(state);
  status_.detail(detail);
  send();
}

void StatusReporter::heartbeat() {
  if (Clock::now() >= next_due()) send();
}

void StatusReporter::flush() { writer_.wait_for_acknowledgments(std::chrono::milliseconds(500)); }

void StatusReporter::send() {
  last_sent_ = Clock::now();
  status_.header().seq(seq_++);
  status_.header().stamp_ns(to_ns(last_sent_));
  if (!writer_.write(status_) && failure_log_.allow()) {
    log::warn("DDS refused a status sample (%llu more not logged)",
              static_cast<unsigned long long>(failure_log_.suppressed()));
  }
}

}  // namespace ddsbot
