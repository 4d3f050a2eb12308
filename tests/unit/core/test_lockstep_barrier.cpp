// The plant's command bookkeeping: the lockstep barrier and the realtime hold.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <vector>

#include "ddsbot_core/lockstep_barrier.hpp"

namespace {

using ddsbot::core::CommandHold;
using ddsbot::core::LockstepBarrier;
using ddsbot::core::Side;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(LockstepBarrier, CompletesOnlyWithBothWheelsForTheExpectedTick) {
  LockstepBarrier b;
  b.expect(5);
  EXPECT_EQ(b.expected_tick(), 5u);
  EXPECT_FALSE(b.complete());
  EXPECT_TRUE(b.offer(Side::left, 5, 1.5));
  EXPECT_FALSE(b.complete());
  EXPECT_EQ(b.missing(), std::vector<Side>{Side::right});
  EXPECT_TRUE(b.offer(Side::right, 5, -2.0));
  EXPECT_TRUE(b.complete());
  EXPECT_TRUE(b.missing().empty());
  EXPECT_DOUBLE_EQ(b.voltages()[Side::left], 1.5);
  EXPECT_DOUBLE_EQ(b.voltages()[Side::right], -2.0);
}

TEST(LockstepBarrier, IgnoresCommandsForOtherTicks) {
  LockstepBarrier b;
  b.expect(10);
  EXPECT_FALSE(b.offer(Side::left, 9, 3.0));   // late answer to the previous tick
  EXPECT_FALSE(b.offer(Side::left, 11, 3.0));  // from the future
  EXPECT_FALSE(b.complete());
  EXPECT_EQ(b.missing(), (std::vector<Side>{Side::left, Side::right}));
  EXPECT_TRUE(b.offer(Side::right, 10, 4.0));
  EXPECT_EQ(b.missing(), std::vector<Side>{Side::left});  // names the silent wheel
  EXPECT_FALSE(b.complete());
  EXPECT_EQ(b.voltages()[Side::left], 0.0);  // the ignored 3 V was not taken
}

TEST(LockstepBarrier, ExpectingTheNextTickForgetsTheLastCommands) {
  LockstepBarrier b;
  b.expect(1);
  b.offer(Side::left, 1, 1.0);
  b.offer(Side::right, 1, 2.0);
  ASSERT_TRUE(b.complete());
  b.expect(2);
  EXPECT_FALSE(b.complete());
  EXPECT_EQ(b.missing().size(), 2u);
  EXPECT_EQ(b.voltages()[Side::left], 0.0);
  EXPECT_EQ(b.voltages()[Side::right], 0.0);
}

TEST(LockstepBarrier, NonFiniteVoltageCountsAsZero) {
  LockstepBarrier b;
  b.expect(3);
  EXPECT_TRUE(b.offer(Side::left, 3, kNaN));
  EXPECT_TRUE(b.offer(Side::right, 3, -kInf));
  EXPECT_TRUE(b.complete());  // the wheel did answer
  EXPECT_EQ(b.voltages()[Side::left], 0.0);
  EXPECT_EQ(b.voltages()[Side::right], 0.0);
}

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kTimeout = 50 * kMs;  // plant.command_timeout_s = 0.05

TEST(CommandHold, AppliesTheValueWhileFreshByStamps) {
  CommandHold h;
  h.offer(Side::left, 100 * kMs, 3.0);
  EXPECT_TRUE(h.fresh(Side::left, 100 * kMs, kTimeout));
  EXPECT_DOUBLE_EQ(h.voltage_at(Side::left, 120 * kMs, kTimeout), 3.0);
  // now - stamp = 50 ms = timeout: still fresh (not older than the timeout).
  EXPECT_DOUBLE_EQ(h.voltage_at(Side::left, 150 * kMs, kTimeout), 3.0);
}

TEST(CommandHold, StaleCommandAppliesZeroNotTheLastValue) {
  CommandHold h;
  h.offer(Side::left, 100 * kMs, 3.0);
  // 50 ms + 1 ns old: stale.
  EXPECT_FALSE(h.fresh(Side::left, 150 * kMs + 1, kTimeout));
  EXPECT_EQ(h.voltage_at(Side::left, 150 * kMs + 1, kTimeout), 0.0);
  EXPECT_EQ(h.voltage_at(Side::left, 1000 * kMs, kTimeout), 0.0);
}

TEST(CommandHold, NeverCommandedWheelGetsZero) {
  CommandHold h;
  h.offer(Side::left, 0, 3.0);
  EXPECT_FALSE(h.fresh(Side::right, 0, kTimeout));
  EXPECT_EQ(h.voltage_at(Side::right, 0, kTimeout), 0.0);
}

TEST(CommandHold, NewerStampReplacesOlderIsIgnored) {
  CommandHold h;
  h.offer(Side::right, 100 * kMs, 2.0);
  h.offer(Side::right, 110 * kMs, -1.0);
  EXPECT_DOUBLE_EQ(h.voltage_at(Side::right, 110 * kMs, kTimeout), -1.0);
  h.offer(Side::right, 105 * kMs, 7.0);  // out of order: older than what we hold
  EXPECT_DOUBLE_EQ(h.voltage_at(Side::right, 110 * kMs, kTimeout), -1.0);
  // Freshness is judged from the 110 ms stamp: fresh until 160 ms.
  EXPECT_DOUBLE_EQ(h.voltage_at(Side::right, 160 * kMs, kTimeout), -1.0);
  EXPECT_EQ(h.voltage_at(Side::right, 161 * kMs, kTimeout), 0.0);
}

TEST(CommandHold, NonFiniteVoltageIsZero) {
  CommandHold h;
  h.offer(Side::left, 100 * kMs, kNaN);
  h.offer(Side::right, 100 * kMs, kInf);
  EXPECT_TRUE(h.fresh(Side::left, 100 * kMs, kTimeout));
  EXPECT_EQ(h.voltage_at(Side::left, 100 * kMs, kTimeout), 0.0);
  EXPECT_EQ(h.voltage_at(Side::right, 100 * kMs, kTimeout), 0.0);
}

}  // namespace
