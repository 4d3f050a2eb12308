// The bridge's foxglove.FrameTransform text: parsed back by nlohmann's JSON
// parser, against values written out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "scene_messages.hpp"

namespace {

using namespace ddsbot::bridge;
using nlohmann::json;

TEST(FrameTransform, AFrameAtAPoseAndTimeParsesBackExactly) {
  // 12.345678901 s; a quarter turn: the quaternion about z of phi = pi/2 is
  // (0, 0, sin(pi/4), cos(pi/4)) = (0, 0, sqrt(2)/2, sqrt(2)/2).
  const json t = json::parse(frame_transform(12'345'678'901, kOdometryFrame, {0.1, -0.25, M_PI / 2}));
  const json expected = {
      {"timestamp", {{"sec", 12}, {"nsec", 345'678'901}}},
      {"parent_frame_id", "world"},
      {"child_frame_id", "base_link"},
      {"translation", {{"x", 0.1}, {"y", -0.25}, {"z", 0.0}}},
      {"rotation", {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(M_PI / 4)}, {"w", std::cos(M_PI / 4)}}}};
  EXPECT_EQ(t, expected) << t.dump();
  // Bit for bit: the text says 0.10000000000000001, which reads back as 0.1.
  EXPECT_EQ(t["translation"]["x"].get<double>(), 0.1);
  // and sin(pi/4) in doubles is sqrt(2)/2 within an ulp (1.1e-16 here).
  EXPECT_NEAR(t["rotation"]["z"].get<double>(), std::sqrt(2.0) / 2, 2.3e-16);
}

TEST(FrameTransform, TheTruthFrameAndAStampBeforeZero) {
  // No rotation: (0, 0, sin 0, cos 0) = (0, 0, 0, 1). A negative stamp is 0.
  const json t = json::parse(frame_transform(-5, kTruthFrame, {-3.0, 2.0, 0.0}));
  EXPECT_EQ(t["child_frame_id"], "truth");
  EXPECT_EQ(t["timestamp"], json({{"sec", 0}, {"nsec", 0}}));
  EXPECT_EQ(t["rotation"]["w"].get<double>(), 1.0);
  EXPECT_EQ(t["rotation"]["z"].get<double>(), 0.0);
  EXPECT_EQ(t["translation"]["x"].get<double>(), -3.0);
}

TEST(FrameTransform, ANonFinitePoseIsStillJson) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const json t = json::parse(frame_transform(1'000'000'000, kOdometryFrame, {nan, 0.0, 0.0}));
  EXPECT_TRUE(t["translation"]["x"].is_null());
  EXPECT_EQ(t["rotation"]["w"].get<double>(), 1.0);
  EXPECT_EQ(t["timestamp"]["sec"], 1);
}

}  // namespace
