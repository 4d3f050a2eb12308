#include "ddsbot_node/node_io.hpp"

#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>

namespace ddsbot {

std::vector<std::string> NodeIo::unmatched() const {
  std::vector<std::string> topics;
  for (const auto& [topic, reader] : must_match_) {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader->get_subscription_matched_status(status);
    if (status.current_count == 0) topics.push_back(topic);
  }
  return topics;
}

}  // namespace ddsbot
