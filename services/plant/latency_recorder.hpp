// State -> command round trip, measured in wall time by the plant: from
// publishing state k to receiving a wheel's command that answers k.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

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
  std::uint64_t tick_ = 0;
  Clock::time_point published_{};
  core::PerWheel<bool> answered_;
  std::vector<double> samples_us_;
};

}  // namespace ddsbot::plant
