// SeqPairer: left and right samples with the same sequence number, in order.
#include <gtest/gtest.h>

#include "ddsbot_core/seq_pairer.hpp"

namespace {

using ddsbot::core::SeqPairer;
using ddsbot::core::Side;

TEST(SeqPairer, PairsSamplesWithTheSameSeq) {
  SeqPairer<int> p;
  p.offer(Side::left, 1, 10);
  EXPECT_FALSE(p.next().has_value());  // the right one is still missing
  p.offer(Side::right, 1, 11);
  const auto pair = p.next();
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->seq, 1u);
  EXPECT_EQ(pair->left, 10);
  EXPECT_EQ(pair->right, 11);
  EXPECT_FALSE(p.next().has_value());  // taken once only
  EXPECT_EQ(p.last_paired(), 1u);
}

TEST(SeqPairer, ArrivalOrderBetweenSidesDoesNotMatter) {
  SeqPairer<int> p;
  p.offer(Side::right, 7, 71);
  p.offer(Side::left, 7, 70);
  const auto pair = p.next();
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->seq, 7u);
  EXPECT_EQ(pair->left, 70);
  EXPECT_EQ(pair->right, 71);
}

TEST(SeqPairer, ReturnsPairsInSeqOrder) {
  SeqPairer<int> p;
  for (std::uint64_t seq : {3u, 1u, 2u}) p.offer(Side::left, seq, static_cast<int>(seq));
  for (std::uint64_t seq : {2u, 3u, 1u}) p.offer(Side::right, seq, static_cast<int>(100 + seq));
  for (std::uint64_t seq = 1; seq <= 3; ++seq) {
    const auto pair = p.next();
    ASSERT_TRUE(pair.has_value());
    EXPECT_EQ(pair->seq, seq);
    EXPECT_EQ(pair->left, static_cast<int>(seq));
    EXPECT_EQ(pair->right, static_cast<int>(100 + seq));
  }
  EXPECT_FALSE(p.next().has_value());
}

TEST(SeqPairer, DropsUnmatchedOlderSamplesOnceANewerPairCompletes) {
  SeqPairer<int> p;
  p.offer(Side::left, 1, 10);  // right 1 lost
  p.offer(Side::left, 2, 20);
  p.offer(Side::right, 3, 31);  // its left partner comes later
  p.offer(Side::right, 2, 21);
  const auto pair = p.next();
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->seq, 2u);  // 1 is skipped: its partner never came
  // A late partner for 1 cannot revive it (1 <= last paired 2).
  p.offer(Side::right, 1, 11);
  EXPECT_FALSE(p.next().has_value());
  // Right 3 is still waiting and pairs when left 3 arrives.
  p.offer(Side::left, 3, 30);
  const auto third = p.next();
  ASSERT_TRUE(third.has_value());
  EXPECT_EQ(third->seq, 3u);
  EXPECT_EQ(third->left, 30);
  EXPECT_EQ(third->right, 31);
}

TEST(SeqPairer, IgnoresReplaysOfAlreadyPairedSeqs) {
  SeqPairer<int> p;
  p.offer(Side::left, 5, 50);
  p.offer(Side::right, 5, 51);
  ASSERT_TRUE(p.next().has_value());
  p.offer(Side::left, 5, 500);  // replay
  p.offer(Side::right, 5, 510);
  p.offer(Side::left, 4, 40);  // late
  p.offer(Side::right, 4, 41);
  EXPECT_FALSE(p.next().has_value());
  EXPECT_EQ(p.last_paired(), 5u);
}

TEST(SeqPairer, NoPairBeforeAnything) {
  SeqPairer<double> p;
  EXPECT_FALSE(p.next().has_value());
  EXPECT_FALSE(p.last_paired().has_value());
}

}  // namespace
