#include "ddsbot_core/motor_model.hpp"

#include <cmath>

namespace ddsbot::core {

MotorState advance_zoh(const MotorState& state, const MotorParams& motor, double voltage_v,
                       double dt_s) {
  const double steady_rad_s = motor.gain_rad_per_v_s * voltage_v;
  const double decay = std::exp(-motor.sigma_per_s * dt_s);
  // expm1 keeps 1 - a accurate when sigma*dt is small.
  const double one_minus_decay = -std::expm1(-motor.sigma_per_s * dt_s);
  const double excess_rad_s = state.velocity_rad_s - steady_rad_s;
  MotorState next;
  next.velocity_rad_s = steady_rad_s + excess_rad_s * decay;
  next.position_rad =
      state.position_rad + steady_rad_s * dt_s + excess_rad_s * one_minus_decay / motor.sigma_per_s;
  return next;
}

double crossing_time_s(const MotorState& state, const MotorParams& motor, double voltage_v,
                       double dt_s, double position_rad, double drift_rad_s) {
  const double start = state.position_rad - position_rad;
  double low_s = 0.0;
  double high_s = dt_s;
  // Halvings down to 0.1 ns: stamps are whole nanoseconds.
  while (high_s - low_s > 1e-10) {
    const double mid_s = 0.5 * (low_s + high_s);
    const double at = advance_zoh(state, motor, voltage_v, mid_s).position_rad +
                      drift_rad_s * mid_s - position_rad;
    if ((at >= 0.0) == (start >= 0.0)) {
      low_s = mid_s;
    } else {
      high_s = mid_s;
    }
  }
  return high_s;
}

}  // namespace ddsbot::core
