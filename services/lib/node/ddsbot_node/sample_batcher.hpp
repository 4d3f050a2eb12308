// The writer's side of ddsbot/recorder/batch (idl/Recorder.idl): a service's
// samples of the per-tick topics, collected and sent on in batches, so that
// the recorder takes a datagram per batch instead of one per sample. Every
// sample still goes out on its own topic first; this only repeats it.
//
// A batch goes when full, when its oldest sample is its max age old
// (checked at each add and by the lifecycle's flush_if_due), and at the
// service's end.
// Its depth and the lockstep clock's recorder window (PlantNode) bound how
// far the recorder can fall behind, so none is lost.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "ddsbot_core/rate_limiter.hpp"
#include "ddsbot_node/cdr_bytes.hpp"
#include "msg/Recorder.h"

namespace ddsbot {

class SampleBatcher {
 public:
  using Clock = std::chrono::steady_clock;
  using Send = std::function<void(msg::SampleBatch&)>;
  // A batch's oldest sample waits at most this long: a recording cut by a
  // crash lacks at most this much (wall time) besides its last chunk.
  static constexpr std::chrono::milliseconds kMaxAge{200};
  // The live batches' (ddsbot/live/batch): what a live view shows lags the
  // run by at most this, while its few samples a second still come a
  // datagram per several of them.
  static constexpr std::chrono::milliseconds kLiveMaxAge{50};
  // idl/Recorder.idl's bounds: a batch's samples, a topic's name, a sample's
  // bytes. 256 samples a batch: at three samples a tick (the plant's) a batch
  // per 85 ticks, which is what brought the recorder's cost to a lockstep
  // run under 10 % (docs/performance.md). The bounds keep a full batch of
  // the largest entries in one UDP datagram (65 500 bytes), unfragmented.
  static constexpr std::size_t kCapacity = 256;
  static constexpr std::size_t kTopicBound = 48;
  static constexpr std::size_t kCdrBound = 128;

  explicit SampleBatcher(Send send, Clock::duration max_age = kMaxAge)
      : send_(std::move(send)), max_age_(max_age) {}

  // Adds a sample as PubSubType serializes it (what its own topic carried).
  template <typename PubSubType>
  void add(const std::string& topic, std::uint64_t writer, typename PubSubType::type& sample,
           std::int64_t written_ns, Clock::time_point now = Clock::now()) {
    cdr_.serialize<PubSubType>(sample);
    add_bytes(topic, writer, sample.header().seq(), sample.header().stamp_ns(), written_ns,
              cdr_.data(), cdr_.size(), now);
  }
  void add_bytes(const std::string& topic, std::uint64_t writer, std::uint64_t seq,
                 std::int64_t stamp_ns, std::int64_t written_ns, const std::uint8_t* cdr,
                 std::size_t size, Clock::time_point now = Clock::now());

  // Sends what is pending, if anything.
  void flush();
  // Sends what is pending if its oldest sample is max_age old.
  void flush_if_due(Clock::time_point now = Clock::now());
  // When flush_if_due would send; nullopt when nothing is pending.
  std::optional<Clock::time_point> due() const;

  std::size_t pending() const { return pending_; }

 private:
  Send send_;
  Clock::duration max_age_;
  msg::SampleBatch batch_;
  std::uint64_t batch_seq_ = 0;
  Clock::time_point oldest_{};
  std::size_t pending_ = 0;  // samples()[0, pending_) are this batch's; the rest kept for reuse
  CdrBytes cdr_;
};

// One writer's samples into a batcher, at most rate_hz a second (wall
// clock, RateLimiter::for_stream, as the bridge limits its channels); 0:
// every one. What a writer sends the live batches (ddsbot/live/batch).
struct ThinnedBatcher {
  ThinnedBatcher() = default;
  ThinnedBatcher(std::shared_ptr<SampleBatcher> to, double rate_hz)
      : batcher(std::move(to)), limiter(core::RateLimiter::for_stream(rate_hz)) {}

  // Whether the sample went into the batch.
  template <typename PubSubType>
  bool add(const std::string& topic, std::uint64_t writer, typename PubSubType::type& sample,
           std::int64_t written_ns,
           SampleBatcher::Clock::time_point now = SampleBatcher::Clock::now()) {
    const auto now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now.time_since_epoch());
    if (!limiter.admit(now_ns.count())) return false;
    batcher->add<PubSubType>(topic, writer, sample, written_ns, now);
    return true;
  }

  std::shared_ptr<SampleBatcher> batcher;
  core::RateLimiter limiter{0.0, 1.0};
};

}  // namespace ddsbot
