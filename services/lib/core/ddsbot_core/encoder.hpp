// Integer counts of a quadrature encoder, and when they change.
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

// A real encoder's two channels are not exactly a quarter cycle apart: the
// edges of one channel (the odd counts, here) sit `phase_error` of a count
// later than the ideal grid. 0 is the ideal encoder above.
struct QuadratureEncoder {
  int counts_per_rev = 0;
  double phase_error = 0.0;  // in counts, within (-0.5, 0.5)

  // Where the count `count` begins, going up.
  double boundary_rad(std::int64_t count) const {
    const double shift = (count % 2 != 0) ? phase_error : 0.0;
    return (static_cast<double>(count) + shift) * kTwoPi / static_cast<double>(counts_per_rev);
  }
  std::int64_t counts(double position_rad) const {
    if (phase_error == 0.0) return encoder_counts(position_rad, counts_per_rev);
    std::int64_t count = encoder_counts(position_rad, counts_per_rev);
    // The shifted boundaries move the count at most one either way.
    while (boundary_rad(count) > position_rad) --count;
    while (boundary_rad(count + 1) <= position_rad) ++count;
    return count;
  }
};

}  // namespace ddsbot::core
