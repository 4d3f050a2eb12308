// The summary's "RSS at 10 %" for runs of any length, --duration 0 included
// (whose column once read 0.0: its tenth was never known during the run).
#include <gtest/gtest.h>

#include "launch/rss_history.hpp"

namespace ddsbot::launcher {
namespace {

TEST(RssHistory, GivesTheReadingAtATenthOfAnOpenEndedRun) {
  RssHistory history;
  // One reading per simulated second for 100 s, RSS = 1000 + t kiB.
  for (int t = 0; t <= 100; ++t) history.add(t, 1000 + t);
  EXPECT_EQ(history.at(0.1 * history.last_sim_s()), 1010);
  EXPECT_EQ(history.at(0.0), 1000);
  EXPECT_EQ(history.at(1000.0), 1100);  // past the end: the last
  EXPECT_EQ(RssHistory().at(5.0), 0);   // no reading: none
}

TEST(RssHistory, StaysBoundedAndNearTheTenthOverALongRun) {
  RssHistory history;
  // A reading every 10 ms of simulated time for 10 000 s: a million readings.
  for (int i = 0; i <= 1'000'000; ++i) history.add(0.01 * i, i);
  EXPECT_LE(history.size(), RssHistory::kCapacity);
  // Thinned by halves, 1 000 000 readings leave a spacing of at most
  // 2^11 = 2048 readings (20.48 s): the tenth (1000 s, reading 100 000) is
  // found within that.
  const long at_tenth = history.at(0.1 * history.last_sim_s());
  EXPECT_GE(at_tenth, 100'000);
  EXPECT_LE(at_tenth, 100'000 + 2048);
}

TEST(RssHistory, ANewerReadingAtTheSameTimeReplacesTheOlder) {
  RssHistory history;
  history.add(1.0, 10);
  history.add(1.0, 12);  // a paused graph: the same simulated time
  EXPECT_EQ(history.size(), 1u);
  EXPECT_EQ(history.at(1.0), 12);
}

}  // namespace
}  // namespace ddsbot::launcher
