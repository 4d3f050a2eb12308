// The bridge's per-channel rate, and a live batch's per-writer one: a
// token bucket checked against counts worked by hand.
#include <gtest/gtest.h>

#include <cstdint>

#include "ddsbot_core/rate_limiter.hpp"

namespace {

using ddsbot::core::RateLimiter;

constexpr std::int64_t kMs = 1'000'000;

int admitted(RateLimiter& limiter, std::int64_t from_ns, std::int64_t step_ns, int count) {
  int n = 0;
  for (int i = 0; i < count; ++i) n += limiter.admit(from_ns + i * step_ns) ? 1 : 0;
  return n;
}

TEST(RateLimiter, ZeroLetsEverythingThrough) {
  RateLimiter limiter(0.0, 20.0);
  EXPECT_EQ(admitted(limiter, 0, 0, 10000), 10000);
}

TEST(RateLimiter, AStreamBelowTheRatePassesWhole) {
  // 100 Hz with +-4 ms of jitter under a 200 Hz limit: each 10 ms brings 2
  // tokens and takes 1, so the bucket stays full.
  RateLimiter limiter(200.0, 20.0);
  int n = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::int64_t jitter = (i % 3 - 1) * 4 * kMs;
    n += limiter.admit(i * 10 * kMs + jitter) ? 1 : 0;
  }
  EXPECT_EQ(n, 1000);
}

TEST(RateLimiter, AFasterStreamIsThinnedToTheRateAfterTheBurst) {
  // 10 kHz for 1 s under 200 Hz with a burst of 20: the 20 in the bucket,
  // then one per 5 ms as the tokens come: 20 + 200 * (1 - 0.0001) = 219.98,
  // so 219 (the last token is not whole until 1 s).
  RateLimiter limiter(200.0, 20.0);
  EXPECT_EQ(admitted(limiter, 0, kMs / 10, 10000), 219);
}

TEST(RateLimiter, ABatchAtOneInstantGetsTheBurstOnly) {
  // 256 samples of a lockstep batch, all at once: the burst's 20; 6 ms
  // later 1.2 tokens more, so one.
  RateLimiter limiter(200.0, 20.0);
  EXPECT_EQ(admitted(limiter, 0, 0, 256), 20);
  EXPECT_EQ(admitted(limiter, 6 * kMs, 0, 256), 1);
  // After 1 s of nothing the bucket is full again, not 200 tokens deep.
  EXPECT_EQ(admitted(limiter, 1006 * kMs, 0, 256), 20);
}

TEST(RateLimiter, TimeGoingBackTakesNoTokensAndGivesNone) {
  RateLimiter limiter(100.0, 1.0);
  EXPECT_TRUE(limiter.admit(100 * kMs));
  EXPECT_FALSE(limiter.admit(50 * kMs));   // earlier: no refill
  EXPECT_FALSE(limiter.admit(105 * kMs));  // half a token since 100 ms
  EXPECT_TRUE(limiter.admit(112 * kMs));   // 0.5 + 0.7 tokens, at most the burst's 1
}

}  // namespace
