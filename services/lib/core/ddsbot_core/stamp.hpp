// Message stamps are integer nanoseconds; config and arithmetic use seconds.
// Every conversion goes through here, so that the plant, the scenario and the
// launcher compute the same ticks and stamps from the same sample period.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>

namespace ddsbot::core {

// Beyond about 146 years a stamp means nothing; clamping there keeps sums
// and differences of stamps far from int64 overflow (about 292 years).
inline constexpr std::int64_t kMaxStampNs = std::int64_t{1} << 62;

// Rounds to the nearest nanosecond. Config bounds every time far below the
// clamp; the clamp (and NaN -> 0) only keeps a mistake from being undefined.
inline std::int64_t to_ns(double seconds) {
  if (std::isnan(seconds)) return 0;
  constexpr double kMaxS = static_cast<double>(kMaxStampNs) * 1e-9;
  if (seconds >= kMaxS) return kMaxStampNs;
  if (seconds <= -kMaxS) return -kMaxStampNs;
  return static_cast<std::int64_t>(std::llround(seconds * 1e9));
}

inline double to_s(std::int64_t nanoseconds) { return static_cast<double>(nanoseconds) * 1e-9; }

// Tick k of a clock with period p is stamped k*p.
inline std::int64_t stamp_at(std::uint64_t tick, std::int64_t period_ns) {
  return static_cast<std::int64_t>(tick) * period_ns;
}

// The tick whose stamp is at or before stamp_ns (0 before the start).
inline std::uint64_t tick_at(std::int64_t stamp_ns, std::int64_t period_ns) {
  return stamp_ns <= 0 || period_ns <= 0 ? 0 : static_cast<std::uint64_t>(stamp_ns / period_ns);
}

// How many ticks a run of duration_s spans: the first tick stamped at or
// after the duration ends it. Integer arithmetic after one rounding to ns, so
// 14 s at 10 ms is exactly 1400 ticks, never 1399 or 1401.
inline std::uint64_t ticks_in(double duration_s, std::int64_t period_ns) {
  const std::int64_t duration_ns = to_ns(duration_s);
  if (duration_ns <= 0 || period_ns <= 0) return 0;
  return static_cast<std::uint64_t>((duration_ns + period_ns - 1) / period_ns);
}

// The time between consecutive samples, from their stamps: the one place a
// dt is computed from messages.
class StampInterval {
 public:
  // Seconds since the previous stamp; nullopt for the first sample and for a
  // stamp that does not advance (a replay or a reordering).
  std::optional<double> advance(std::int64_t stamp_ns) {
    std::optional<double> dt_s;
    if (last_ns_ && stamp_ns > *last_ns_) dt_s = to_s(stamp_ns - *last_ns_);
    if (!last_ns_ || stamp_ns > *last_ns_) last_ns_ = stamp_ns;
    return dt_s;
  }
  std::optional<std::int64_t> last_ns() const { return last_ns_; }

 private:
  std::optional<std::int64_t> last_ns_;
};

}  // namespace ddsbot::core
