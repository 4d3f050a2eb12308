// Message stamps are integer nanoseconds; config and arithmetic use seconds.
// Every conversion goes through here, so that the plant and the scenario
// compute the same tick stamps from the same sample period.
#pragma once

#include <cmath>
#include <cstdint>

namespace ddsbot::core {

inline std::int64_t to_ns(double seconds) {
  return static_cast<std::int64_t>(std::llround(seconds * 1e9));
}

inline double to_s(std::int64_t nanoseconds) { return static_cast<double>(nanoseconds) * 1e-9; }

}  // namespace ddsbot::core
