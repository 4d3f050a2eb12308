#include "ddsbot_node/node_io.hpp"

#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>

#include "ddsbot_node/topics.hpp"
#include "msg/RecorderPubSubTypes.h"

namespace ddsbot {

std::vector<std::string> NodeIo::unmatched() const {
  std::vector<std::string> topics;
  for (const MustMatch& m : must_match_) {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    m.reader->get_subscription_matched_status(status);
    if (status.current_count >= m.writers) continue;
    topics.push_back(m.writers == 1 ? m.topic
                                    : m.topic + " (" + std::to_string(status.current_count) +
                                          " of " + std::to_string(m.writers) + " writers)");
  }
  return topics;
}

std::shared_ptr<SampleBatcher> NodeIo::batch_writer(const char* topic,
                                                   SampleBatcher::Clock::duration max_age) {
  writes_.push_back(topic);  // declared for --print-io and the permissions too
  if (bus_ != nullptr) return nullptr;
  // Reliable, as the control path's writers: to the bridge's best-effort
  // reader it keeps no acknowledgement traffic. A refused batch is its
  // reader's loss, which the recorder's sequence check reports.
  auto writer = participant_->make_writer<msg::SampleBatchPubSubType>(topic, dds::Channel::batch,
                                                                      dds::Writers::shared);
  return std::make_shared<SampleBatcher>(
      [writer](msg::SampleBatch& batch) mutable { writer.write(batch); }, max_age);
}

void NodeIo::batch_for_recorder() {
  if (graph_batches_) return;
  graph_batches_ = true;
  batcher_ = batch_writer(topics::kRecorderBatch, SampleBatcher::kMaxAge);
}

void NodeIo::batch_for_live_view(double rate_hz) {
  if (live_batches_) return;
  live_batches_ = true;
  live_rate_hz_ = rate_hz;
  live_batcher_ = batch_writer(topics::kLiveBatch, SampleBatcher::kLiveMaxAge);
}

}  // namespace ddsbot
