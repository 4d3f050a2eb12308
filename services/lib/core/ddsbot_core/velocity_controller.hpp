// Wheel velocity control law, course §3.5: u = Kp*error, saturated at the battery
// voltage; optionally with an integrator (anti-windup) and feedforward.
#pragma once

#include "ddsbot_core/motor_model.hpp"

namespace ddsbot::core {

struct VelocityControllerParams {
  double kp_v_s_per_rad{};
  double ki_v_per_rad{};             // 0: pure P, as in the course
  double feedforward_v_s_per_rad{};  // 1/K to add u_ff = setpoint/K; 0 for none
  double limit_v{};                  // saturation, the battery voltage
};

// Feedforward that cancels the motor's DC gain: u_ff = setpoint/K.
inline double feedforward_v_s_per_rad(const MotorParams& motor) {
  return 1.0 / motor.gain_rad_per_v_s;
}

// K*Kp/(1 + K*Kp): the fraction of a constant setpoint that a P loop around
// the first-order motor settles at (course §3.4: within 20 % needs K*Kp >= 4).
inline double p_steady_state_fraction(double kp_v_s_per_rad, const MotorParams& motor) {
  const double loop_gain = motor.gain_rad_per_v_s * kp_v_s_per_rad;
  return loop_gain / (1.0 + loop_gain);
}

class VelocityController {
 public:
  explicit VelocityController(const VelocityControllerParams& params);

  // Returns the saturated voltage. The integrator only integrates while that
  // does not push further into saturation (conditional integration), so it
  // cannot wind up during a long saturated stretch.
  double update(double setpoint_rad_s, double measured_rad_s, double dt_s);
  void reset() { integral_v_ = 0.0; }
  // New gains from the next update on; the integral (in volts) is kept.
  void retune(double kp_v_s_per_rad, double ki_v_per_rad) {
    params_.kp_v_s_per_rad = kp_v_s_per_rad;
    params_.ki_v_per_rad = ki_v_per_rad;
  }
  double integral_v() const { return integral_v_; }

 private:
  VelocityControllerParams params_;
  double integral_v_ = 0.0;  // ki * integral of error: already in volts
};

}  // namespace ddsbot::core
