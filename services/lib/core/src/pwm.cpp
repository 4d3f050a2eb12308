#include "ddsbot_core/pwm.hpp"

#include <algorithm>
#include <cmath>

namespace ddsbot::core {

int pwm_duty(double requested_v, const PwmParams& pwm) {
  if (!std::isfinite(requested_v)) return 0;
  const double full_scale = static_cast<double>(pwm.pwm_max);
  const double magnitude =
      std::min(full_scale, std::round(full_scale * std::fabs(requested_v) / pwm.battery_v));
  const int duty = static_cast<int>(magnitude);
  return requested_v < 0.0 ? -duty : duty;
}

double duty_voltage(int duty, const PwmParams& pwm) {
  return pwm.battery_v * static_cast<double>(duty) / static_cast<double>(pwm.pwm_max);
}

}  // namespace ddsbot::core
