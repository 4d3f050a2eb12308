#include <cmath>

#include "ddsbot_core/pose.hpp"

namespace ddsbot::core {

namespace {
constexpr double kStraightThresholdRad = 1e-6;
}

Pose2D integrate_pose(const Pose2D& pose, double ds_m, double dphi_rad, IntegrationMethod method) {
  Pose2D next = pose;
  next.phi_rad = pose.phi_rad + dphi_rad;
  if (method == IntegrationMethod::euler) {
    next.x_m += ds_m * std::cos(pose.phi_rad);
    next.y_m += ds_m * std::sin(pose.phi_rad);
  } else if (std::fabs(dphi_rad) < kStraightThresholdRad) {
    const double mid_rad = pose.phi_rad + 0.5 * dphi_rad;
    next.x_m += ds_m * std::cos(mid_rad);
    next.y_m += ds_m * std::sin(mid_rad);
  } else {
    const double radius_m = ds_m / dphi_rad;
    next.x_m += radius_m * (std::sin(next.phi_rad) - std::sin(pose.phi_rad));
    next.y_m -= radius_m * (std::cos(next.phi_rad) - std::cos(pose.phi_rad));
  }
  return next;
}

BodyDelta body_delta(double left_m, double right_m, double wheel_base_m) {
  return BodyDelta{0.5 * (left_m + right_m), (right_m - left_m) / wheel_base_m};
}

}  // namespace ddsbot::core
