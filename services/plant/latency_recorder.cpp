#include "latency_recorder.hpp"

#include <cstdio>

#include "ddsbot_core/statistics.hpp"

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
    samples_us_.push_back(std::chrono::duration<double, std::micro>(when - entry.when).count());
    return;
  }
}

std::string LatencyRecorder::summary() const {
  if (samples_us_.empty()) return "";
  char text[200];
  std::snprintf(
      text, sizeof text,
      "state->command round trip: n=%zu median %.0f us, p99 %.0f us, max %.0f us%s",
      samples_us_.size(), core::percentile(samples_us_, 0.5), core::percentile(samples_us_, 0.99),
      core::percentile(samples_us_, 1.0),
      unanswered_ > 0 ? (", " + std::to_string(unanswered_) + " ticks unanswered").c_str() : "");
  return text;
}

}  // namespace ddsbot::plant
