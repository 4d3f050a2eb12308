// Absolute deadlines, wake-up latency, and skipping (not bursting) missed ticks.
#include <gtest/gtest.h>

#include "ddsbot_core/cyclic_clock.hpp"

namespace {

using ddsbot::core::CyclicClock;

constexpr std::int64_t kMs = 1'000'000;

TEST(CyclicClock, DeadlinesStayOnTheGridWhateverTheLateness) {
  CyclicClock clock(10 * kMs);
  clock.start(1000);
  EXPECT_EQ(clock.deadline_ns(), 1000 + 10 * kMs);
  EXPECT_FALSE(clock.due(1000 + 10 * kMs - 1));
  EXPECT_TRUE(clock.due(1000 + 10 * kMs));
  // Woken 3 ms late: the next deadline is still start + 20 ms, not wake + 10 ms.
  EXPECT_EQ(clock.tick(1000 + 13 * kMs), 0u);
  EXPECT_EQ(clock.deadline_ns(), 1000 + 20 * kMs);
  EXPECT_EQ(clock.tick(1000 + 20 * kMs), 0u);  // on time
  EXPECT_EQ(clock.deadline_ns(), 1000 + 30 * kMs);
  EXPECT_EQ(clock.ticks(), 2u);
  EXPECT_EQ(clock.overruns(), 0u);
  EXPECT_EQ(clock.wake_latency().max_ns(), 3 * kMs);
  EXPECT_EQ(clock.wake_latency().min_ns(), 0);
}

TEST(CyclicClock, MissedDeadlinesAreSkippedAndCounted) {
  CyclicClock clock(10 * kMs);
  clock.start(0);  // deadlines 10, 20, 30, 40, ... ms
  // Woken at 35 ms for the 10 ms deadline: 20 and 30 were missed (25 ms late,
  // floor(25/10) = 2). No burst: the next deadline is 40 ms.
  EXPECT_EQ(clock.tick(35 * kMs), 2u);
  EXPECT_EQ(clock.deadline_ns(), 40 * kMs);
  EXPECT_EQ(clock.overruns(), 1u);
  EXPECT_EQ(clock.skipped(), 2u);
  // Exactly one period late also misses one deadline: 50 ms for 40 ms.
  EXPECT_EQ(clock.tick(50 * kMs), 1u);
  EXPECT_EQ(clock.deadline_ns(), 60 * kMs);
  EXPECT_EQ(clock.overruns(), 2u);
  EXPECT_EQ(clock.skipped(), 3u);
  EXPECT_EQ(clock.ticks(), 2u);
}

}  // namespace
