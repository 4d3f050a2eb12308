// Wheel velocity control law, seed 3.5: u = Kp*error, saturated at the battery
// voltage; optionally with an integrator (anti-windup) and feedforward.
#pragma once

namespace ddsbot::core {

struct VelocityControllerParams {
  double kp_v_s_per_rad = 2.0;
  double ki_v_per_rad = 0.0;             // 0: pure P, as in the seed
  double feedforward_v_s_per_rad = 0.0;  // 1/K to add u_ff = setpoint/K; 0 for none
  double limit_v = 7.8;                  // saturation, the battery voltage
};

class VelocityController {
 public:
  explicit VelocityController(const VelocityControllerParams& params);

  // Returns the saturated voltage. The integrator only integrates while that
  // does not push further into saturation (conditional integration), so it
  // cannot wind up during a long saturated stretch.
  double update(double setpoint_rad_s, double measured_rad_s, double dt_s);
  void reset() { integral_v_ = 0.0; }
  double integral_v() const { return integral_v_; }

 private:
  VelocityControllerParams params_;
  double integral_v_ = 0.0;  // ki * integral of error: already in volts
};

}  // namespace ddsbot::core
