// A wait timeout that a stopped process does not trip on waking.
#include <gtest/gtest.h>

#include "ddsbot_core/progress_timeout.hpp"

namespace {

using ddsbot::core::ProgressTimeout;

constexpr std::int64_t kMs = 1'000'000;

TEST(ProgressTimeout, ExpiresAfterTheTimeoutOfRegularWakeUps) {
  ProgressTimeout timeout(500 * kMs, 100 * kMs);
  timeout.progress(0);
  EXPECT_EQ(timeout.next_check_ns(), 100 * kMs);
  for (int i = 1; i <= 4; ++i) timeout.observe(i * 100 * kMs);
  EXPECT_FALSE(timeout.expired());  // 400 ms
  EXPECT_EQ(timeout.waited_ns(), 400 * kMs);
  timeout.observe(500 * kMs);
  EXPECT_TRUE(timeout.expired());
}

TEST(ProgressTimeout, ALongGapCountsAsOneSlice) {
  // The whole graph was stopped for 60 s (Ctrl-Z, then fg): the first wake-up
  // after it counts 100 ms, not 60 s, so the peers get their time to answer.
  ProgressTimeout timeout(5000 * kMs, 100 * kMs);
  timeout.progress(0);
  timeout.observe(60'000 * kMs);
  EXPECT_EQ(timeout.waited_ns(), 100 * kMs);
  EXPECT_FALSE(timeout.expired());
}

TEST(ProgressTimeout, ProgressStartsTheCountAgain) {
  ProgressTimeout timeout(300 * kMs, 100 * kMs);
  timeout.progress(0);
  timeout.observe(100 * kMs);
  timeout.observe(200 * kMs);
  timeout.progress(250 * kMs);
  timeout.observe(350 * kMs);
  EXPECT_EQ(timeout.waited_ns(), 100 * kMs);
  EXPECT_FALSE(timeout.expired());
  // The last check before expiry is shortened to what is left: 200 ms more.
  timeout.observe(450 * kMs);
  EXPECT_EQ(timeout.next_check_ns(), 550 * kMs);
}

}  // namespace
