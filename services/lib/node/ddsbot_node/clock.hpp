// A node's wall clock as the core counts time: int64 nanoseconds. The one
// conversion between the two, both ways.
#pragma once

#include <chrono>
#include <cstdint>

namespace ddsbot {

using SteadyClock = std::chrono::steady_clock;

inline std::int64_t to_ns(SteadyClock::time_point t) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
}

inline SteadyClock::time_point time_point_at_ns(std::int64_t ns) {
  return SteadyClock::time_point(std::chrono::nanoseconds(ns));
}

}  // namespace ddsbot
