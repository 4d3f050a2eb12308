// A fresh folder per test, and comparisons that tell NaN from a number.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "scratch_dir.hpp"

namespace ddsbot::testing {

inline std::string fresh_dir(const std::string& name) { return scratch_dir("recording_" + name); }

// Bit for bit: an exact round trip keeps -0.0 and the last digit; NaN is NaN.
inline void expect_same_bits(const std::vector<double>& expected, const std::vector<double>& got,
                             const std::string& what) {
  ASSERT_EQ(expected.size(), got.size()) << what;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    if (std::isnan(expected[i])) {
      EXPECT_TRUE(std::isnan(got[i])) << what << "[" << i << "]";
    } else {
      EXPECT_EQ(std::memcmp(&expected[i], &got[i], sizeof(double)), 0)
          << what << "[" << i << "]: " << expected[i] << " came back as " << got[i];
    }
  }
}

}  // namespace ddsbot::testing
