// A fixed-period schedule on absolute deadlines, in the manner of cactus-rt's
// CyclicThread: deadline k is start + k*period, so lateness never piles up.
// The caller sleeps until deadline_ns() and calls tick() when it wakes.
//
// Missed ticks: a wake-up one whole period or more after its deadline has
// missed the deadlines in between. They are skipped and counted, never made
// up in a burst: the next deadline is the first one on the grid after now.
#pragma once

#include <cstdint>

#include "ddsbot_core/latency_histogram.hpp"

namespace ddsbot::core {

class CyclicClock {
 public:
  explicit CyclicClock(std::int64_t period_ns) : period_ns_(period_ns) {}

  // The first deadline is one period after now_ns.
  void start(std::int64_t now_ns);
  std::int64_t deadline_ns() const { return deadline_ns_; }
  bool due(std::int64_t now_ns) const { return now_ns >= deadline_ns_; }

  // At a wake-up at or after the deadline: records the wake-up latency and
  // moves to the next deadline. Returns how many deadlines were skipped.
  std::uint64_t tick(std::int64_t now_ns);

  std::uint64_t ticks() const { return ticks_; }
  std::uint64_t overruns() const { return overruns_; }  // wake-ups that missed a deadline
  std::uint64_t skipped() const { return skipped_; }    // deadlines missed in all
  const LatencyHistogram& wake_latency() const { return latency_; }
  std::int64_t period_ns() const { return period_ns_; }

 private:
  std::int64_t period_ns_;
  std::int64_t deadline_ns_ = 0;
  std::uint64_t ticks_ = 0;
  std::uint64_t overruns_ = 0;
  std::uint64_t skipped_ = 0;
  LatencyHistogram latency_;
};

}  // namespace ddsbot::core
