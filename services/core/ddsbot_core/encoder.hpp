#pragma once

#include <cmath>
#include <cstdint>

namespace ddsbot::core {

inline constexpr double kTwoPi = 6.283185307179586476925286766559;

// Integer counts of a quadrature encoder whose wheel has turned position_rad:
// floor, because a count is registered only once its edge has been crossed.
inline std::int64_t encoder_counts(double position_rad, int counts_per_rev) {
  return static_cast<std::int64_t>(
      std::floor(position_rad * static_cast<double>(counts_per_rev) / kTwoPi));
}

inline double counts_to_rad(std::int64_t counts, int counts_per_rev) {
  return static_cast<double>(counts) * kTwoPi / static_cast<double>(counts_per_rev);
}

}  // namespace ddsbot::core
