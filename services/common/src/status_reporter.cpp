#include "ddsbot_common/status_reporter.hpp"

#include <utility>

#include "ddsbot_common/topics.hpp"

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
  if (std::chrono::steady_clock::now() - last_sent_ >= std::chrono::seconds(1)) send();
}

void StatusReporter::send() {
  last_sent_ = std::chrono::steady_clock::now();
  status_.header().seq(seq_++);
  status_.header().stamp_ns(
      std::chrono::duration_cast<std::chrono::nanoseconds>(last_sent_.time_since_epoch()).count());
  writer_.write(status_);
}

}  // namespace ddsbot
