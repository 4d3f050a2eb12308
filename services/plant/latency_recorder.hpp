// State -> command round trip, measured in wall time by the plant: from
// publishing state k to receiving a wheel's command that answers k. Answers
// that come after later ticks were published still count, up to kWindow
// ticks. Memory stays flat however long the run: a fixed-size histogram.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <string>

#include "ddsbot_core/latency_histogram.hpp"
#include "ddsbot_core/side.hpp"

namespace ddsbot::plant {

class LatencyRecorder {
 public:
  using Clock = std::chrono::steady_clock;

  void state_published(std::uint64_t tick, Clock::time_point when);
  void command_received(core::Side side, std::uint64_t state_seq, Clock::time_point when);
  // "round trip: n=..., median ... us, p99 ... us" or "" if nothing was measured.
  std::string summary() const;

 private:
  struct Published {
    std::uint64_t tick;
    Clock::time_point when;
    core::PerWheel<bool> answered;
  };
  static constexpr std::size_t kWindow = 64;

  std::deque<Published> published_;
  core::LatencyHistogram round_trip_;
  std::uint64_t unanswered_ = 0;  // ticks that fell out of the window without both answers
};

}  // namespace ddsbot::plant
