// percentile (linear interpolation between closest ranks) and mean.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ddsbot_core/statistics.hpp"

namespace {

using ddsbot::core::mean;
using ddsbot::core::percentile;

TEST(Statistics, PercentileInterpolatesBetweenRanks) {
  const std::vector<double> v{5.0, 3.0, 1.0, 4.0, 2.0};  // unsorted on purpose
  // rank = p*(n - 1): p = 0.5 -> 2 -> 3; p = 0.99 -> 3.96 -> 4 + 0.96*(5 - 4) = 4.96.
  EXPECT_DOUBLE_EQ(percentile(v, 0.5), 3.0);
  EXPECT_NEAR(percentile(v, 0.99), 4.96, 1e-12);
  // p = 0.1 -> rank 0.4 -> 1 + 0.4*(2 - 1) = 1.4.
  EXPECT_NEAR(percentile(v, 0.1), 1.4, 1e-12);
  EXPECT_DOUBLE_EQ(percentile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(percentile(v, 1.0), 5.0);
}

TEST(Statistics, PercentileClampsPAndHandlesEdgeSizes) {
  const std::vector<double> v{10.0, 20.0};
  EXPECT_DOUBLE_EQ(percentile(v, -1.0), 10.0);
  EXPECT_DOUBLE_EQ(percentile(v, 2.0), 20.0);
  EXPECT_DOUBLE_EQ(percentile(v, 0.25), 12.5);  // 10 + 0.25*10
  EXPECT_DOUBLE_EQ(percentile({7.0}, 0.9), 7.0);
  EXPECT_TRUE(std::isnan(percentile({}, 0.5)));
}

TEST(Statistics, Mean) {
  EXPECT_DOUBLE_EQ(mean({1.0, 2.0, 3.0, 4.0, 5.0}), 3.0);  // 15/5
  EXPECT_DOUBLE_EQ(mean({-1.0, 1.0, 0.5}), 0.5 / 3.0);
  EXPECT_TRUE(std::isnan(mean({})));
}

}  // namespace
