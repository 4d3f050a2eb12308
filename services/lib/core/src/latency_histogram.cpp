#include "ddsbot_core/latency_histogram.hpp"

#include <algorithm>
#include <cmath>

namespace ddsbot::core {

namespace {
int top_bit(std::uint64_t value) { return 63 - __builtin_clzll(value); }
}  // namespace

std::size_t LatencyHistogram::bucket_of(std::uint64_t value) {
  if (value < kLinear) return static_cast<std::size_t>(value);
  const int bit = std::min(top_bit(value), kTopBit - 1);
  const int shift = bit - kSubBits;
  // value >> shift lies in [64, 127] for bit = top bit: the bucket within its power of two.
  const std::uint64_t sub =
      std::min<std::uint64_t>(value >> shift, (std::uint64_t{2} << kSubBits) - 1) -
      (std::uint64_t{1} << kSubBits);
  return kLinear + static_cast<std::size_t>(bit - kSubBits - 1) * (std::size_t{1} << kSubBits) +
         static_cast<std::size_t>(sub);
}

std::uint64_t LatencyHistogram::bucket_low(std::size_t index) {
  if (index < kLinear) return index;
  const std::size_t group = (index - kLinear) >> kSubBits;
  const std::size_t sub = (index - kLinear) & ((std::size_t{1} << kSubBits) - 1);
  const int shift = static_cast<int>(group) + 1;
  return (static_cast<std::uint64_t>(sub) + (std::uint64_t{1} << kSubBits)) << shift;
}

std::uint64_t LatencyHistogram::bucket_width(std::size_t index) {
  if (index < kLinear) return 1;
  return std::uint64_t{1} << (((index - kLinear) >> kSubBits) + 1);
}

void LatencyHistogram::record(std::int64_t value_ns) {
  const std::int64_t value = std::max<std::int64_t>(value_ns, 0);
  ++counts_[bucket_of(static_cast<std::uint64_t>(value))];
  min_ns_ = count_ == 0 ? value : std::min(min_ns_, value);
  max_ns_ = count_ == 0 ? value : std::max(max_ns_, value);
  sum_ns_ += static_cast<long double>(value);
  ++count_;
}

double LatencyHistogram::mean_ns() const {
  return count_ == 0 ? 0.0 : static_cast<double>(sum_ns_ / static_cast<long double>(count_));
}

std::int64_t LatencyHistogram::quantile_ns(double q) const {
  if (count_ == 0) return 0;
  const double clamped = std::clamp(q, 0.0, 1.0);
  // Nearest rank: the smallest value with at least ceil(q*n) values at or below it.
  const auto rank = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::ceil(clamped * static_cast<double>(count_))));
  if (rank >= count_) return max_ns_;  // the top rank is known exactly
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i + 1 < kBuckets; ++i) {
    seen += counts_[i];
    if (seen >= rank) {
      const std::uint64_t middle = bucket_low(i) + (bucket_width(i) - 1) / 2;
      return std::clamp(static_cast<std::int64_t>(middle), min_ns_, max_ns_);
    }
  }
  return max_ns_;  // in the top bucket, which has no upper bound
}

}  // namespace ddsbot::core
