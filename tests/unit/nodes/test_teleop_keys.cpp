// teleop's keys: what the terminal's bytes mean, and what each key does to
// the twist (steps of 0.05 m/s and 0.25 rad/s, bounded, space to zero).
#include <gtest/gtest.h>

#include "teleop_keys.hpp"

namespace ddsbot::teleop {
namespace {

TEST(TeleopKeys, LettersArrowsAndAnArrowCutBetweenTwoReads) {
  std::string pending;
  EXPECT_EQ(decode_keys("wsad q", pending),
            (std::vector<Key>{Key::faster, Key::slower, Key::left, Key::right, Key::stop, Key::quit}));
  EXPECT_EQ(decode_keys("\x1b[A\x1b[D\x1b", pending), (std::vector<Key>{Key::faster, Key::left}));
  EXPECT_EQ(pending, "\x1b");
  EXPECT_EQ(decode_keys("[B", pending), std::vector<Key>{Key::slower});  // the rest of ESC [ B
  EXPECT_TRUE(decode_keys("xyz\x1b[Z", pending).empty());
  EXPECT_EQ(decode_keys("\x03", pending), std::vector<Key>{Key::quit});  // Ctrl-C
}

TEST(TeleopKeys, StepsAreBoundedAndReturnToZeroExactly) {
  const TeleopSteps steps;
  TeleopTwist t;
  for (int i = 0; i < 3; ++i) t = apply_key(t, Key::faster, steps);
  EXPECT_DOUBLE_EQ(t.linear_m_s, 0.15);  // 3 x 0.05
  for (int i = 0; i < 3; ++i) t = apply_key(t, Key::slower, steps);
  EXPECT_EQ(t.linear_m_s, 0.0);
  for (int i = 0; i < 100; ++i) t = apply_key(t, Key::faster, steps);
  EXPECT_EQ(t.linear_m_s, 0.5);  // max_linear_m_s
  t = apply_key(t, Key::left, steps);
  EXPECT_EQ(t.angular_rad_s, 0.25);
  t = apply_key(t, Key::stop, steps);
  EXPECT_EQ(t.linear_m_s, 0.0);
  EXPECT_EQ(t.angular_rad_s, 0.0);
}

}  // namespace
}  // namespace ddsbot::teleop
