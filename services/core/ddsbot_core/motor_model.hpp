// First-order DC motor, seed section 3.1: omega(s)/V(s) = K*sigma/(s + sigma).
#pragma once

namespace ddsbot::core {

struct MotorParams {
  double gain_rad_per_v_s{};  // K
  double sigma_per_s{};       // sigma
};

struct MotorState {
  double velocity_rad_s = 0.0;
  double position_rad = 0.0;
};

// Advances the motor by dt_s with the voltage held constant (zero-order hold).
// The solution is exact, not forward Euler: with a = exp(-sigma*dt) and the
// steady state w_ss = K*V,
//   w(dt)     = w_ss + (w0 - w_ss)*a
//   theta(dt) = theta0 + w_ss*dt + (w0 - w_ss)*(1 - a)/sigma
MotorState advance_zoh(const MotorState& state, const MotorParams& motor, double voltage_v,
                       double dt_s);

}  // namespace ddsbot::core
