#include "ddsbot_core/velocity_controller.hpp"

#include <algorithm>
#include <cmath>

namespace ddsbot::core {

VelocityController::VelocityController(const VelocityControllerParams& params) : params_(params) {}

double VelocityController::update(double setpoint_rad_s, double measured_rad_s, double dt_s) {
  // A non-finite input is a fault upstream: command nothing and keep the
  // integrator clean, since one NaN would poison it for good.
  if (!std::isfinite(setpoint_rad_s) || !std::isfinite(measured_rad_s)) return 0.0;
  const double error_rad_s = setpoint_rad_s - measured_rad_s;
  const double base_v =
      params_.feedforward_v_s_per_rad * setpoint_rad_s + params_.kp_v_s_per_rad * error_rad_s;
  if (params_.ki_v_per_rad > 0.0) {
    const double candidate_v = integral_v_ + params_.ki_v_per_rad * error_rad_s * dt_s;
    const double unsaturated_v = base_v + candidate_v;
    const bool pushes_further = (unsaturated_v > params_.limit_v && error_rad_s > 0.0) ||
                                (unsaturated_v < -params_.limit_v && error_rad_s < 0.0);
    if (!pushes_further) integral_v_ = candidate_v;
  }
  return std::clamp(base_v + integral_v_, -params_.limit_v, params_.limit_v);
}

}  // namespace ddsbot::core
