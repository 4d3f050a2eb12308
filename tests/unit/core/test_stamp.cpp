// Stamps and ticks: the one conversion every service shares.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ddsbot_core/stamp.hpp"

namespace {

using namespace ddsbot::core;

constexpr std::int64_t kPeriod = 10'000'000;  // 10 ms

TEST(Stamp, RoundsToTheNearestNanosecond) {
  EXPECT_EQ(to_ns(0.01), 10'000'000);
  EXPECT_EQ(to_ns(1.0000000004), 1'000'000'000);
  EXPECT_EQ(to_ns(1.0000000006), 1'000'000'001);
  EXPECT_EQ(to_ns(-0.5), -500'000'000);
}

TEST(Stamp, HugeAndNonFiniteTimesDoNotOverflow) {
  // 1e10 s is 1e19 ns, beyond int64 (9.2e18): clamped to 2^62 ns (146 years)
  // instead of llround's undefined result.
  EXPECT_EQ(to_ns(1e10), kMaxStampNs);
  EXPECT_EQ(to_ns(1e308), kMaxStampNs);
  EXPECT_EQ(to_ns(std::numeric_limits<double>::infinity()), kMaxStampNs);
  EXPECT_EQ(to_ns(-1e308), -kMaxStampNs);
  EXPECT_EQ(to_ns(std::nan("")), 0);
  // A clamped stamp plus a year still fits in int64: 2^62 + 3.2e16 < 2^63.
  EXPECT_GT(kMaxStampNs + to_ns(3600.0 * 24 * 365), 0);
}

TEST(Stamp, TickOfAStampAndStampOfATick) {
  EXPECT_EQ(stamp_at(1400, kPeriod), 14'000'000'000);
  EXPECT_EQ(tick_at(14'000'000'000, kPeriod), 1400u);
  EXPECT_EQ(tick_at(14'009'999'999, kPeriod), 1400u);  // floor
  EXPECT_EQ(tick_at(-5, kPeriod), 0u);
}

TEST(Stamp, TicksInADurationAreExact) {
  // 14/0.01 in doubles is 1400.0000000000002; in integer ns it is exactly 1400.
  EXPECT_EQ(ticks_in(14.0, to_ns(0.01)), 1400u);
  EXPECT_EQ(ticks_in(4.0, to_ns(0.01)), 400u);
  // A duration between ticks ends at the next tick: 0.014 s -> tick 2 (20 ms).
  EXPECT_EQ(ticks_in(0.014, kPeriod), 2u);
  EXPECT_EQ(ticks_in(0.0, kPeriod), 0u);
  // 1 ms period, 60 s: 60000.
  EXPECT_EQ(ticks_in(60.0, to_ns(0.001)), 60000u);
}

TEST(StampInterval, GivesTheTimeBetweenConsecutiveStamps) {
  StampInterval interval;
  EXPECT_EQ(interval.advance(100), std::nullopt);  // first sample: no interval
  EXPECT_DOUBLE_EQ(interval.advance(10'000'100).value(), 0.01);
  EXPECT_EQ(interval.advance(10'000'100), std::nullopt);         // no advance: replay
  EXPECT_EQ(interval.advance(50), std::nullopt);                 // backwards: ignored
  EXPECT_DOUBLE_EQ(interval.advance(30'000'100).value(), 0.02);  // from the newest
}

}  // namespace
