// The topic tap: every topic of a run read as it came, each sample handed on
// as its CDR bytes (what DDS carried, by the type's own generated
// serializer) with its seq, stamp and writer. The recorder writes what it
// taps into the MCAP; the Foxglove bridge forwards the same to its clients.
// The one place that maps a recorded topic's IDL type to its reader.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ddsbot_node/node_io.hpp"
#include "ddsbot_node/recorded_topics.hpp"

namespace ddsbot {

struct TappedSample {
  std::size_t topic = 0;  // index into TopicTap::topics()
  std::uint64_t seq = 0;
  std::int64_t stamp_ns = 0;
  std::uint64_t writer = 0;  // differs between writers of one topic
  std::int64_t written_ns = 0;  // when its writer wrote it: wall clock, ns since the epoch
  const std::vector<std::uint8_t>* cdr = nullptr;  // valid during the callback
};

// Where a lockstep graph's per-tick topics (topics::batched_in_lockstep)
// come from instead of their own readers: a batch topic
// (ddsbot/recorder/batch or ddsbot/live/batch), whose reader must have
// matched `writers` writers before READY (0: no wait).
struct FromBatches {
  const char* topic = nullptr;
  int writers = 0;
};

class TopicTap {
 public:
  using OnSample = std::function<void(const TappedSample&)>;
  // A reader on each topic; `before_ready` says which must have matched a
  // writer before the service is READY. `channel`: stream (reliable) for
  // whoever must see every sample, latest (best effort) for a live view.
  // `batches`, if given: the topics a lockstep graph batches are read from
  // there instead (every service of the graph writes its batches, for the
  // recorder; 0 for no wait); reliably for stream, best effort for latest
  // (dds::Channel::batch, batch_best_effort).
  TopicTap(NodeIo& io, std::vector<topics::RecordedTopic> topics,
           const std::function<bool(const topics::RecordedTopic&)>& before_ready = nullptr,
           dds::Channel channel = dds::Channel::stream,
           std::optional<FromBatches> batches = std::nullopt);
  ~TopicTap();
  TopicTap(const TopicTap&) = delete;
  TopicTap& operator=(const TopicTap&) = delete;

  const std::vector<topics::RecordedTopic>& topics() const { return topics_; }
  // Takes every sample waiting on every topic, in topic order; returns how many.
  std::size_t drain(const OnSample& on_sample);

  struct Tap;  // one topic's reader (topic_tap.cpp)

 private:
  std::vector<topics::RecordedTopic> topics_;
  std::vector<std::unique_ptr<Tap>> taps_;  // null for a topic taken from batches
  std::unique_ptr<Tap> batches_;
};

}  // namespace ddsbot
