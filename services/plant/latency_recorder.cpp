#include "latency_recorder.hpp"

#include <cstdio>

namespace ddsbot::plant {

void LatencyRecorder::state_published(std::uint64_t tick, Clock::time_point when) {
  published_.push_back(Published{tick, when, {}});
  if (published_.size() > kWindow) {
    const Published& oldest = published_.front();
    if (!oldest.answered[core::Side::left] || !oldest.answered[core::Side::right]) ++unanswered_;
    published_.pop_front();
  }
}

void LatencyRecorder::command_received(core::Side side, std::uint64_t state_seq,
                                       Clock::time_point when) {
  for (Published& entry : published_) {
    if (entry.tick != state_seq || entry.answered[side]) continue;
    entry.answered[side] = true;
    round_trip_.record(
        std::chrono::duration_cast<std::chrono::nanoseconds>(when - entry.when).count());
    return;
  }
}

std::string LatencyRecorder::summary() const {
  if (round_trip_.count() == 0) return "";
  char text[200];
  std::snprintf(
      text, sizeof text,
      "state->command round trip: n=%llu median %.0f us, p99 %.0f us, max %.0f us%s",
      static_cast<unsigned long long>(round_trip_.count()),
      1e-3 * static_cast<double>(round_trip_.quantile_ns(0.5)),
      1e-3 * static_cast<double>(round_trip_.quantile_ns(0.99)),
      1e-3 * static_cast<double>(round_trip_.max_ns()),
      unanswered_ > 0 ? (", " + std::to_string(unanswered_) + " ticks unanswered").c_str() : "");
  return text;
}

}  // namespace ddsbot::plant
