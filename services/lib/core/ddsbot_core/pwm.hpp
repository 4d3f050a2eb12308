// The motor shield's PWM: what voltage the wheel really gets for a request.
#pragma once

namespace ddsbot::core {

struct PwmParams {
  double battery_v{};
  int pwm_max{};  // full scale: 255 for 8-bit analogWrite
};

// Signed duty in [-pwm_max, pwm_max]: round(pwm_max*|u|/Vbat), capped, with u's
// sign (course §3.5's PWM = 255*abs(Voltage)/Battery_Voltage, min(PWM,255); the course
// truncates by integer conversion, we round, as the firmware will). A non-finite
// request is a fault and gets duty 0.
int pwm_duty(double requested_v, const PwmParams& pwm);

// The average voltage a duty applies: Vbat*duty/pwm_max.
double duty_voltage(int duty, const PwmParams& pwm);

// Both in one: the voltage that actually reaches the motor.
inline double applied_voltage(double requested_v, const PwmParams& pwm) {
  return duty_voltage(pwm_duty(requested_v, pwm), pwm);
}

}  // namespace ddsbot::core
