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

}  // namespace ddsbot::core
