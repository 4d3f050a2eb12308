#include "ddsbot_node/topic_tap.hpp"

#include <map>
#include <string_view>
#include <stdexcept>

#include "ddsbot_node/cdr_bytes.hpp"
#include "ddsbot_node/topics.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/LinkPubSubTypes.h"
#include "msg/MonitorPubSubTypes.h"
#include "msg/ParameterPubSubTypes.h"
#include "msg/RecorderPubSubTypes.h"
#include "msg/StatusPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"

namespace ddsbot {

struct TopicTap::Tap {
  std::function<std::size_t(std::size_t index, const OnSample&)> drain;
};

namespace {

template <class PubSub>
std::unique_ptr<TopicTap::Tap> tap_of(NodeIo& io, const std::string& topic, bool before_ready,
                                      dds::Channel channel) {
  auto input = std::make_shared<Input<PubSub>>(
      io.reader<PubSub>(topic, channel, before_ready ? Match::before_ready : Match::any_time));
  // One payload and one byte buffer per topic, reused: no allocation per
  // sample once they have grown to the type's size.
  auto cdr = std::make_shared<CdrBytes>();
  auto bytes = std::make_shared<std::vector<std::uint8_t>>();
  auto tap = std::make_unique<TopicTap::Tap>();
  tap->drain = [input, cdr, bytes](std::size_t index, const TopicTap::OnSample& on_sample) {
    typename PubSub::type sample;
    std::uint64_t writer = 0;
    std::int64_t written_ns = 0;
    std::size_t n = 0;
    while (input->take(sample, &written_ns, &writer)) {
      ++n;
      cdr->serialize<PubSub>(sample);
      bytes->assign(cdr->data(), cdr->data() + cdr->size());
      on_sample(TappedSample{index, sample.header().seq(), sample.header().stamp_ns(), writer,
                             written_ns, bytes.get()});
    }
    return n;
  };
  return tap;
}

// Every type of idl/ that a run's topics carry.
std::unique_ptr<TopicTap::Tap> tap_for(NodeIo& io, const topics::RecordedTopic& t, bool first,
                                       dds::Channel c) {
  const std::string& type = t.type_name;
  if (type == msg::WheelStatePubSubType().getName()) return tap_of<msg::WheelStatePubSubType>(io, t.topic, first, c);
  if (type == msg::WheelCommandPubSubType().getName()) return tap_of<msg::WheelCommandPubSubType>(io, t.topic, first, c);
  if (type == msg::WheelSetpointPubSubType().getName()) return tap_of<msg::WheelSetpointPubSubType>(io, t.topic, first, c);
  if (type == msg::BodyCommandPubSubType().getName()) return tap_of<msg::BodyCommandPubSubType>(io, t.topic, first, c);
  if (type == msg::OdometryEstimatePubSubType().getName()) return tap_of<msg::OdometryEstimatePubSubType>(io, t.topic, first, c);
  if (type == msg::Pose2DPubSubType().getName()) return tap_of<msg::Pose2DPubSubType>(io, t.topic, first, c);
  if (type == msg::TickDigestBatchPubSubType().getName()) return tap_of<msg::TickDigestBatchPubSubType>(io, t.topic, first, c);
  if (type == msg::LinkHealthPubSubType().getName()) return tap_of<msg::LinkHealthPubSubType>(io, t.topic, first, c);
  if (type == msg::ServiceStatusPubSubType().getName()) return tap_of<msg::ServiceStatusPubSubType>(io, t.topic, first, c);
  if (type == msg::RecorderProgressPubSubType().getName()) return tap_of<msg::RecorderProgressPubSubType>(io, t.topic, first, c);
  if (type == msg::ParameterChangePubSubType().getName()) return tap_of<msg::ParameterChangePubSubType>(io, t.topic, first, c);
  throw std::logic_error("topic tap: no reader for " + t.topic + " (" + type + ")");
}

// The batches of a batch topic, each sample handed on as if its own topic
// had brought it; a topic not in `topics` is dropped.
std::unique_ptr<TopicTap::Tap> batch_tap(NodeIo& io, const std::vector<topics::RecordedTopic>& topics,
                                         const FromBatches& from, dds::Channel channel) {
  auto input = std::make_shared<Input<msg::SampleBatchPubSubType>>(io.reader<msg::SampleBatchPubSubType>(
      from.topic,
      channel == dds::Channel::latest ? dds::Channel::batch_best_effort : dds::Channel::batch,
      from.writers > 0 ? Match::before_ready : Match::any_time, from.writers));
  auto index_of = std::make_shared<std::map<std::string, std::size_t, std::less<>>>();
  for (std::size_t i = 0; i < topics.size(); ++i) {
    if (topics::batched_in_lockstep(topics[i].topic)) (*index_of)[topics[i].topic] = i;
  }
  auto tap = std::make_unique<TopicTap::Tap>();
  tap->drain = [input, index_of](std::size_t, const TopicTap::OnSample& on_sample) {
    msg::SampleBatch batch;
    std::size_t n = 0;
    while (input->take(batch)) {
      for (const msg::BatchedSample& s : batch.samples()) {
        const auto found = index_of->find(std::string_view(s.topic().c_str(), s.topic().size()));
        if (found == index_of->end()) continue;
        ++n;
        on_sample(TappedSample{found->second, s.seq(), s.stamp_ns(), s.writer(), s.written_ns(),
                               &s.cdr()});
      }
    }
    return n;
  };
  return tap;
}

}  // namespace

TopicTap::TopicTap(NodeIo& io, std::vector<topics::RecordedTopic> topics,
                   const std::function<bool(const topics::RecordedTopic&)>& before_ready,
                   dds::Channel channel, std::optional<FromBatches> batches)
    : topics_(std::move(topics)) {
  const bool from_batches = batches.has_value();
  for (const topics::RecordedTopic& t : topics_) {
    if (from_batches && topics::batched_in_lockstep(t.topic)) {
      taps_.push_back(nullptr);
      continue;
    }
    taps_.push_back(tap_for(io, t, before_ready && before_ready(t), channel));
  }
  if (from_batches) batches_ = batch_tap(io, topics_, *batches, channel);
}

TopicTap::~TopicTap() = default;

std::size_t TopicTap::drain(const OnSample& on_sample) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < taps_.size(); ++i) {
    if (taps_[i]) n += taps_[i]->drain(i, on_sample);
  }
  if (batches_) n += batches_->drain(0, on_sample);
  return n;
}

}  // namespace ddsbot
