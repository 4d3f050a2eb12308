#include "latency_recorder.hpp"

#include <cstdio>

#include "ddsbot_core/statistics.hpp"

namespace ddsbot::plant {

void LatencyRecorder::state_published(std::uint64_t tick, Clock::time_point when) {
  tick_ = tick;
  published_ = when;
  answered_ = {};
}

void LatencyRecorder::command_received(core::Side side, std::uint64_t state_seq,
                                       Clock::time_point when) {
  if (state_seq != tick_ || answered_[side]) return;
  answered_[side] = true;
  samples_us_.push_back(std::chrono::duration<double, std::micro>(when - published_).count());
}

std::string LatencyRecorder::summary() const {
  if (samples_us_.empty()) return "";
  char text[160];
  std::snprintf(text, sizeof text, "state->command round trip: n=%zu median %.0f us, p99 %.0f us",
                samples_us_.size(), core::percentile(samples_us_, 0.5),
                core::percentile(samples_us_, 0.99));
  return text;
}

}  // namespace ddsbot::plant
