// Firmware seq and sample times as the run's seq and stamps.
#include <gtest/gtest.h>

#include "ddsbot_uno_link/stamp_mapper.hpp"

namespace {

using ddsbot::gateway::StampMapper;

constexpr std::int64_t kPeriodNs = 10'000'000;

TEST(StampMapper, TheFirmwaresNumbersAreTheRunsNumbers) {
  // Sample k is at k*period since sample 0: seq and stamp as they are.
  StampMapper m(kPeriodNs);
  const auto first = m.map(0, 0);
  EXPECT_EQ(first.seq, 0u);
  EXPECT_EQ(first.stamp_ns, 0);
  const auto second = m.map(1, 10'000);
  EXPECT_EQ(second.seq, 1u);
  EXPECT_EQ(second.stamp_ns, 10'000'000);
  // An edge 2.5 ms before the second sample.
  EXPECT_EQ(m.stamp_of(7'500), 7'500'000);
}

TEST(StampMapper, ARestartedGatewayMapsAsItsPredecessorDid) {
  // Joining at sample 250 (2.5 s), it needs nothing from the one before.
  StampMapper m(kPeriodNs);
  const auto joined = m.map(250, 2'500'000);
  EXPECT_EQ(joined.seq, 250u);
  EXPECT_EQ(joined.stamp_ns, 2'500'000'000);
}

TEST(StampMapper, GapsAreLostSamplesAndKeepTheirPlace) {
  StampMapper m(kPeriodNs);
  m.map(10, 100'000);
  const auto later = m.map(13, 130'000);  // 11 and 12 never arrived
  EXPECT_EQ(later.seq, 13u);
  EXPECT_EQ(later.stamp_ns, 130'000'000);
  EXPECT_EQ(m.lost(), 2u);
}

TEST(StampMapper, TimeWrappingEveryHourAndAQuarter) {
  // 2^32 us = 4294.967296 s: the sample after the wrap is 10 ms later, not -4295 s.
  StampMapper m(kPeriodNs);
  const auto before = m.map(429496, 0xFFFFFFFFu - 4999);  // 5 ms before the wrap
  const auto after = m.map(429497, 5000);
  EXPECT_EQ(after.stamp_ns - before.stamp_ns, 10'000'000);
  EXPECT_EQ(m.stamp_of(0xFFFFFFFFu - 999) - before.stamp_ns, 4'000'000);  // 1 ms before the wrap
}

TEST(StampMapper, ABoardResetContinuesOnePeriodLater) {
  StampMapper m(kPeriodNs);
  m.map(0, 0);
  m.map(1, 10'000);
  m.map(2, 20'000);  // seq 2, stamp 20 ms
  m.board_reset();
  const auto fresh = m.map(0, 0);
  EXPECT_EQ(fresh.seq, 3u);
  EXPECT_EQ(fresh.stamp_ns, 30'000'000);
  EXPECT_EQ(m.map(1, 10'000).stamp_ns, 40'000'000);
  EXPECT_EQ(m.stamp_of(5'000), 35'000'000);  // an edge of the new session
  EXPECT_EQ(m.lost(), 0u);
}

TEST(StampMapper, ASeqThatGoesBackIsAResetToo) {
  // A reset whose hello was lost: the numbers start again.
  StampMapper m(kPeriodNs);
  m.map(500, 5'000'000);
  const auto fresh = m.map(0, 0);
  EXPECT_EQ(fresh.seq, 501u);
  EXPECT_EQ(fresh.stamp_ns, 5'010'000'000);
}

}  // namespace
