#include "ddsbot_node/sample_batcher.hpp"

namespace ddsbot {

namespace {
// The IDL's bounds (idl/Recorder.idl): a batch's samples, a topic's name, a sample's bytes.
constexpr std::size_t kBatchCapacity = 64;
constexpr std::size_t kTopicBound = 64;
constexpr std::size_t kCdrBound = 256;
}  // namespace

void SampleBatcher::add_bytes(const std::string& topic, std::uint64_t writer, std::uint64_t seq,
                              std::int64_t stamp_ns, std::int64_t written_ns,
                              const std::uint8_t* cdr, std::size_t size, Clock::time_point now) {
  // Only the small per-tick types are batched (topics::batched_in_lockstep):
  // anything bigger is a programming error, not a run's condition.
  if (topic.size() > kTopicBound || size > kCdrBound) {
    throw std::logic_error("sample batch: " + topic + " (" + std::to_string(size) +
                           " bytes) does not fit a BatchedSample");
  }
  if (batch_.samples().empty()) oldest_ = now;
  msg::BatchedSample& s = batch_.samples().emplace_back();
  s.topic(topic);
  s.writer(writer);
  s.seq(seq);
  s.stamp_ns(stamp_ns);
  s.written_ns(written_ns);
  s.cdr().assign(cdr, cdr + size);
  if (batch_.samples().size() >= kBatchCapacity || now - oldest_ >= kMaxAge) flush();
}

void SampleBatcher::flush() {
  if (batch_.samples().empty()) return;
  batch_.header().seq(batch_seq_++);
  batch_.header().stamp_ns(batch_.samples().back().stamp_ns());
  send_(batch_);
  batch_.samples().clear();
}

void SampleBatcher::flush_if_due(Clock::time_point now) {
  if (const auto at = due(); at && now >= *at) flush();
}

std::optional<SampleBatcher::Clock::time_point> SampleBatcher::due() const {
  if (batch_.samples().empty()) return std::nullopt;
  return oldest_ + kMaxAge;
}

}  // namespace ddsbot
