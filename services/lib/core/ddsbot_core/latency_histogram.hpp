// Quantiles of durations in fixed memory, for runs of any length: a
// log-linear histogram in the manner of HdrHistogram. Values below 128 ns
// have their own bucket; above, each power of two is split into 64 buckets,
// so a reported quantile is within 1/64 (1.6 %) of the true one. Written by
// hand because HdrHistogram is not among the Debian packages we may use, and
// what we need of it is this one page.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace ddsbot::core {

class LatencyHistogram {
 public:
  // Negative values count as 0; values beyond about 18 minutes share the top bucket.
  void record(std::int64_t value_ns);

  std::uint64_t count() const { return count_; }
  std::int64_t min_ns() const { return count_ == 0 ? 0 : min_ns_; }
  std::int64_t max_ns() const { return max_ns_; }
  double mean_ns() const;
  // Nearest-rank quantile, q in [0, 1]: the middle of the bucket that holds
  // it, clamped to [min, max]. 0 when empty.
  std::int64_t quantile_ns(double q) const;

 private:
  static constexpr int kSubBits = 6;                                  // 64 buckets per power of two
  static constexpr int kTopBit = 40;                                  // 2^40 ns, about 18 minutes
  static constexpr std::size_t kLinear = std::size_t{2} << kSubBits;  // 128 exact buckets
  static constexpr std::size_t kBuckets =
      kLinear + static_cast<std::size_t>(kTopBit - kSubBits - 1) * (std::size_t{1} << kSubBits);

  static std::size_t bucket_of(std::uint64_t value);
  static std::uint64_t bucket_low(std::size_t index);
  static std::uint64_t bucket_width(std::size_t index);

  std::array<std::uint64_t, kBuckets> counts_{};
  std::uint64_t count_ = 0;
  std::int64_t min_ns_ = 0;
  std::int64_t max_ns_ = 0;
  long double sum_ns_ = 0.0L;
};

}  // namespace ddsbot::core
