#include "ddsbot_node/sample_batcher.hpp"

#include <stdexcept>
#include <vector>

namespace ddsbot {

void SampleBatcher::add_bytes(const std::string& topic, std::uint64_t writer, std::uint64_t seq,
                              std::int64_t stamp_ns, std::int64_t written_ns,
                              const std::uint8_t* cdr, std::size_t size, Clock::time_point now) {
  // Only the small per-tick types are batched (topics::batched_in_lockstep):
  // anything bigger is a programming error, not a run's condition.
  if (topic.size() > kTopicBound || size > kCdrBound) {
    throw std::logic_error("sample batch: " + topic + " (" + std::to_string(size) +
                           " bytes) does not fit a BatchedSample");
  }
  if (pending_ == 0) oldest_ = now;
  // The entries of earlier batches are overwritten, their byte buffers
  // reused: no allocation per sample once a full batch has been sent.
  std::vector<msg::BatchedSample>& samples = batch_.samples();
  if (pending_ == samples.size()) samples.emplace_back();
  msg::BatchedSample& s = samples[pending_++];
  s.topic(topic);
  s.writer(writer);
  s.seq(seq);
  s.stamp_ns(stamp_ns);
  s.written_ns(written_ns);
  s.cdr().assign(cdr, cdr + size);
  if (pending_ >= kCapacity || now - oldest_ >= max_age_) flush();
}

void SampleBatcher::flush() {
  if (pending_ == 0) return;
  // A batch sent before it is full (by age, at the end) drops the entries kept beyond it.
  std::vector<msg::BatchedSample>& samples = batch_.samples();
  if (pending_ < samples.size()) samples.resize(pending_);
  batch_.header().seq(batch_seq_++);
  batch_.header().stamp_ns(samples.back().stamp_ns());
  send_(batch_);
  pending_ = 0;
}

void SampleBatcher::flush_if_due(Clock::time_point now) {
  if (const auto at = due(); at && now >= *at) flush();
}

std::optional<SampleBatcher::Clock::time_point> SampleBatcher::due() const {
  if (pending_ == 0) return std::nullopt;
  return oldest_ + max_age_;
}

}  // namespace ddsbot
