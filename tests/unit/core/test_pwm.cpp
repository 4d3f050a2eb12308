// The motor shield's PWM: round to the nearest duty, keep the sign, saturate at
// the battery, and treat a non-finite request as a fault (0).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ddsbot_core/pwm.hpp"

namespace {

using ddsbot::core::applied_voltage;
using ddsbot::core::duty_voltage;
using ddsbot::core::pwm_duty;
using ddsbot::core::PwmParams;

const PwmParams kPwm{7.8, 255};
constexpr double kStepV = 7.8 / 255.0;  // one duty step: 0.0305882 V

TEST(Pwm, RoundsToNearestDutyNotTruncates) {
  // 1.0 V: 255*1/7.8 = 32.69 -> 33 (the course's truncation would give 32).
  EXPECT_EQ(pwm_duty(1.0, kPwm), 33);
  // 0.99 V: 255*0.99/7.8 = 32.37 -> 32.
  EXPECT_EQ(pwm_duty(0.99, kPwm), 32);
  // 33*7.8/255 = 257.4/255 = 1.0094117647 V.
  EXPECT_NEAR(applied_voltage(1.0, kPwm), 1.0094117647, 1e-10);
}

TEST(Pwm, KeepsTheSign) {
  EXPECT_EQ(pwm_duty(-1.0, kPwm), -33);
  EXPECT_NEAR(applied_voltage(-1.0, kPwm), -1.0094117647, 1e-10);
  EXPECT_EQ(pwm_duty(0.0, kPwm), 0);
  EXPECT_EQ(applied_voltage(0.0, kPwm), 0.0);
  // Below half a step (0.0153 V) both signs round to 0.
  EXPECT_EQ(pwm_duty(0.01, kPwm), 0);
  EXPECT_EQ(pwm_duty(-0.01, kPwm), 0);
}

TEST(Pwm, SaturatesAtTheBattery) {
  EXPECT_EQ(pwm_duty(7.8, kPwm), 255);
  EXPECT_EQ(pwm_duty(10.0, kPwm), 255);  // 255*10/7.8 = 326.9 -> capped at 255
  EXPECT_EQ(pwm_duty(-100.0, kPwm), -255);
  EXPECT_DOUBLE_EQ(applied_voltage(10.0, kPwm), 7.8);
  EXPECT_DOUBLE_EQ(applied_voltage(-100.0, kPwm), -7.8);
  EXPECT_DOUBLE_EQ(applied_voltage(1e300, kPwm), 7.8);
}

TEST(Pwm, NonFiniteRequestGivesZero) {
  EXPECT_EQ(pwm_duty(std::numeric_limits<double>::quiet_NaN(), kPwm), 0);
  EXPECT_EQ(pwm_duty(std::numeric_limits<double>::infinity(), kPwm), 0);
  EXPECT_EQ(pwm_duty(-std::numeric_limits<double>::infinity(), kPwm), 0);
  EXPECT_EQ(applied_voltage(std::numeric_limits<double>::quiet_NaN(), kPwm), 0.0);
}

TEST(Pwm, DutyVoltageIsLinear) {
  // Vbat*duty/pwm_max: 128 -> 7.8*128/255 = 3.9152941176 V.
  EXPECT_NEAR(duty_voltage(128, kPwm), 3.9152941176, 1e-10);
  EXPECT_NEAR(duty_voltage(-128, kPwm), -3.9152941176, 1e-10);
  EXPECT_DOUBLE_EQ(duty_voltage(255, kPwm), 7.8);
  EXPECT_EQ(duty_voltage(0, kPwm), 0.0);
}

TEST(Pwm, QuantizationErrorIsAtMostHalfAStepInsideTheRange) {
  // Round to nearest: |applied - requested| <= step/2 = 0.0153 V for |u| <= 7.8.
  // Slack 1e-12 V for the double arithmetic.
  for (int i = -7800; i <= 7800; ++i) {
    const double u = static_cast<double>(i) * 1e-3;
    ASSERT_LE(std::fabs(applied_voltage(u, kPwm) - u), 0.5 * kStepV + 1e-12) << "u = " << u;
  }
}

TEST(Pwm, FineResolutionMakesQuantizationNegligible) {
  // pwm_max = 1'000'000: one step is 7.8e-6 V, the error at most 3.9e-6 V.
  const PwmParams fine{7.8, 1'000'000};
  EXPECT_EQ(pwm_duty(1.0, fine), 128205);  // 1e6/7.8 = 128205.13 -> 128205
  EXPECT_NEAR(applied_voltage(1.0, fine), 1.0, 3.9e-6);
}

}  // namespace
