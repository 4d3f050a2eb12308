// Fixed-memory quantiles: within 1/64 of the exact order statistic.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "ddsbot_core/latency_histogram.hpp"

namespace {

using ddsbot::core::LatencyHistogram;

TEST(LatencyHistogram, EmptyReportsZero) {
  const LatencyHistogram h;
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.quantile_ns(0.5), 0);
  EXPECT_EQ(h.max_ns(), 0);
}

TEST(LatencyHistogram, SmallValuesAreExact) {
  LatencyHistogram h;
  for (int v = 1; v <= 100; ++v) h.record(v);
  // Nearest rank of 1..100: p50 is the 50th value, p99 the 99th.
  EXPECT_EQ(h.quantile_ns(0.5), 50);
  EXPECT_EQ(h.quantile_ns(0.99), 99);
  EXPECT_EQ(h.quantile_ns(1.0), 100);
  EXPECT_EQ(h.min_ns(), 1);
  EXPECT_DOUBLE_EQ(h.mean_ns(), 50.5);
}

TEST(LatencyHistogram, LargeValuesAreWithinOneSixtyFourth) {
  // 1 us .. 100 ms in 1 us steps: the exact p50 is 50 ms, p99 99 ms, p99.9 99.9 ms.
  LatencyHistogram h;
  for (std::int64_t us = 1; us <= 100'000; ++us) h.record(us * 1000);
  EXPECT_EQ(h.count(), 100'000u);
  for (const auto& [q, exact] : {std::pair{0.5, 50e6}, {0.99, 99e6}, {0.999, 99.9e6}}) {
    EXPECT_NEAR(static_cast<double>(h.quantile_ns(q)), exact, exact / 64.0) << q;
  }
  EXPECT_EQ(h.max_ns(), 100'000'000);  // min and max are exact
  EXPECT_EQ(h.min_ns(), 1000);
  EXPECT_NEAR(h.mean_ns(), 50'000'500.0, 1e-3);
}

TEST(LatencyHistogram, NegativeAndHugeValuesAreKept) {
  LatencyHistogram h;
  h.record(-5);                // counts as 0
  h.record(int64_t{1} << 50);  // beyond the top bucket: clamped there, max still exact
  EXPECT_EQ(h.min_ns(), 0);
  EXPECT_EQ(h.max_ns(), int64_t{1} << 50);
  EXPECT_EQ(h.quantile_ns(1.0), int64_t{1} << 50);  // clamped to max
}

TEST(LatencyHistogram, MemoryDoesNotGrowWithSamples) {
  // The point of it: a week at 1 kHz is 6e8 samples in the same few kilobytes.
  EXPECT_LT(sizeof(LatencyHistogram), 20'000u);
}

}  // namespace
