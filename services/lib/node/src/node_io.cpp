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

void NodeIo::batch_for_recorder() {
  if (graph_batches_) return;
  graph_batches_ = true;
  writes_.push_back(topics::kRecorderBatch);  // declared for --print-io and the permissions too
  if (bus_ != nullptr) return;
  auto writer = participant_->make_writer<msg::SampleBatchPubSubType>(
      topics::kRecorderBatch, dds::Channel::batch, dds::Writers::shared);
  // Only the recorder reads it: a refused batch is the recorder's loss,
  // which its sequence check reports.
  batcher_ = std::make_shared<SampleBatcher>(
      [writer](msg::SampleBatch& batch) mutable { writer.write(batch); });
}

void NodeIo::batch_for_live_view(double rate_hz) {
  if (live_batches_) return;
  live_batches_ = true;
  live_rate_hz_ = rate_hz;
  writes_.push_back(topics::kLiveBatch);
  if (bus_ != nullptr) return;
  // A reliable writer, as the control path's: with only best-effort readers
  // (the bridge's) it keeps no acknowledgement traffic.
  auto writer = participant_->make_writer<msg::SampleBatchPubSubType>(
      topics::kLiveBatch, dds::Channel::batch, dds::Writers::shared);
  live_batcher_ = std::make_shared<SampleBatcher>(
      [writer](msg::SampleBatch& batch) mutable { writer.write(batch); }, SampleBatcher::kLiveMaxAge);
}

}  // namespace ddsbot
