// First-order DC motor, course section 3.1: omega(s)/V(s) = K*sigma/(s + sigma).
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

// When, within (0, dt_s], the motor started in `state` (its position also
// drifting by drift_rad_s, as the plant's noise does) reaches position_rad,
// given that it ends on the other side of it: bisection on the exact
// solution, to 0.1 ns.
double crossing_time_s(const MotorState& state, const MotorParams& motor, double voltage_v,
                       double dt_s, double position_rad, double drift_rad_s = 0.0);

}  // namespace ddsbot::core
