// When the gateway sends a command frame, and with which voltages.
#include <gtest/gtest.h>

#include "ddsbot_uno_link/command_assembler.hpp"

namespace {

using ddsbot::core::Side;
using ddsbot::gateway::AssembledCommand;
using ddsbot::gateway::CommandAssembler;

constexpr std::int64_t kMs = 1'000'000;

TEST(CommandAssembler, SendsOnceBothWheelsAnswered) {
  CommandAssembler a(8 * kMs);
  EXPECT_FALSE(a.take(0).has_value());  // nothing published: nothing to answer
  // Sample run seq 1 (firmware seq 101), stamp 10 ms, published at 0.
  a.on_sample(1, 10 * kMs, 101, 0);
  EXPECT_EQ(a.deadline_ns(), 8 * kMs);
  a.on_command(Side::left, 1, 10 * kMs, 1.5);
  EXPECT_FALSE(a.take(1 * kMs).has_value());  // the right wheel has not answered
  a.on_command(Side::right, 1, 10 * kMs, -2.0);
  const auto sent = a.take(2 * kMs);
  ASSERT_TRUE(sent.has_value());
  EXPECT_TRUE(sent->on_time());
  EXPECT_DOUBLE_EQ(sent->voltage_v[Side::left], 1.5);
  EXPECT_DOUBLE_EQ(sent->voltage_v[Side::right], -2.0);
  EXPECT_EQ(sent->answers_fw_seq, 101u);
  EXPECT_EQ(sent->waited_since_ns, 0);
  EXPECT_FALSE(a.deadline_ns().has_value());
  EXPECT_FALSE(a.take(3 * kMs).has_value());  // sent once only
}

TEST(CommandAssembler, AtTheTimeoutAWheelWithoutAnAnswerGetsZero) {
  // 10 ms period, 8 ms timeout: a command must answer its own sample in time.
  CommandAssembler a(8 * kMs);
  a.on_sample(1, 10 * kMs, 1, 0);
  a.on_command(Side::left, 1, 10 * kMs, 3.0);
  EXPECT_FALSE(a.take(8 * kMs - 1).has_value());
  auto sent = a.take(8 * kMs);
  ASSERT_TRUE(sent.has_value());
  EXPECT_FALSE(sent->on_time());
  EXPECT_DOUBLE_EQ(sent->voltage_v[Side::left], 3.0);
  EXPECT_TRUE(sent->zeroed[Side::right]);
  EXPECT_DOUBLE_EQ(sent->voltage_v[Side::right], 0.0);
  // The right wheel's answer to sample 1 comes at 9 ms; sample 2 (stamp
  // 20 ms) at 10 ms. When the left answers sample 2, both wheels have news,
  // but the right's answers stamp 10 ms < 20 - 8 = 12 ms: too old, 0 V.
  a.on_command(Side::right, 1, 10 * kMs, 4.0);
  EXPECT_FALSE(a.take(9 * kMs).has_value());  // the left has nothing new
  a.on_sample(2, 20 * kMs, 2, 10 * kMs);
  a.on_command(Side::left, 2, 20 * kMs, 2.5);
  sent = a.take(11 * kMs);
  ASSERT_TRUE(sent.has_value());
  EXPECT_DOUBLE_EQ(sent->voltage_v[Side::left], 2.5);
  EXPECT_TRUE(sent->zeroed[Side::right]);
  EXPECT_EQ(sent->answers_fw_seq, 2u);
}

TEST(CommandAssembler, AtAShortPeriodALateAnswerStillCounts) {
  // 2 ms period, 8 ms timeout; the right controller answers a sample late,
  // after the next one is out.
  CommandAssembler a(8 * kMs);
  a.on_sample(10, 20 * kMs, 510, 0);
  a.on_command(Side::left, 10, 20 * kMs, 1.0);
  a.on_sample(11, 22 * kMs, 511, 2 * kMs);
  a.on_command(Side::right, 10, 20 * kMs, 1.25);  // sample 10's, at 2.5 ms
  const auto sent = a.take(2500000);
  ASSERT_TRUE(sent.has_value());
  // Both had news: the left's answer to 10 and the right's to 10. Stamp
  // 20 ms >= 22 - 8 = 14 ms: usable.
  EXPECT_TRUE(sent->on_time());
  EXPECT_DOUBLE_EQ(sent->voltage_v[Side::right], 1.25);
  EXPECT_EQ(sent->answers_fw_seq, 510u);  // the oldest answered
  EXPECT_EQ(sent->waited_since_ns, 0);    // sample 10 waited since 0
}

TEST(CommandAssembler, TheDeadlineIsTheOldestWaitingSamples) {
  // Silent controllers: samples at 0, 2 and 4 ms do not push the deadline on.
  CommandAssembler a(8 * kMs);
  a.on_sample(1, 2 * kMs, 1, 0);
  a.on_sample(2, 4 * kMs, 2, 2 * kMs);
  a.on_sample(3, 6 * kMs, 3, 4 * kMs);
  EXPECT_EQ(a.deadline_ns(), 8 * kMs);
  const auto sent = a.take(8 * kMs);
  ASSERT_TRUE(sent.has_value());
  EXPECT_TRUE(sent->zeroed[Side::left]);
  EXPECT_TRUE(sent->zeroed[Side::right]);
  EXPECT_EQ(sent->answers_fw_seq, 3u);  // nothing answered: the newest
}

TEST(CommandAssembler, AnOlderCommandNeverReplacesANewerOne) {
  CommandAssembler a(8 * kMs);
  a.on_sample(5, 10 * kMs, 5, 0);
  a.on_command(Side::left, 5, 10 * kMs, 2.0);
  a.on_command(Side::left, 4, 8 * kMs, -6.0);  // overtaken on the way
  a.on_command(Side::right, 5, 10 * kMs, 2.0);
  const auto sent = a.take(1 * kMs);
  ASSERT_TRUE(sent.has_value());
  EXPECT_DOUBLE_EQ(sent->voltage_v[Side::left], 2.0);
}

}  // namespace
