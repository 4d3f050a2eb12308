#include "ddsbot_core/cyclic_clock.hpp"

namespace ddsbot::core {

void CyclicClock::start(std::int64_t now_ns) { deadline_ns_ = now_ns + period_ns_; }

std::uint64_t CyclicClock::tick(std::int64_t now_ns) {
  const std::int64_t late_ns = now_ns - deadline_ns_;
  latency_.record(late_ns);
  ++ticks_;
  std::uint64_t missed = 0;
  if (late_ns >= period_ns_) {
    missed = static_cast<std::uint64_t>(late_ns / period_ns_);
    ++overruns_;
    skipped_ += missed;
  }
  deadline_ns_ += static_cast<std::int64_t>(missed + 1) * period_ns_;
  return missed;
}

}  // namespace ddsbot::core
