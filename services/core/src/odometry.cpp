#include "ddsbot_core/odometry.hpp"

#include "ddsbot_core/encoder.hpp"

namespace ddsbot::core {

Odometry::Odometry(const OdometryParams& params) : params_(params) {}

double Odometry::counts_to_m(std::int64_t counts) const {
  return counts_to_rad(counts, params_.counts_per_rev) * params_.wheel_radius_m;
}

void Odometry::update(std::int64_t left_counts, std::int64_t right_counts, double dt_s) {
  if (!initialised_) {
    initialised_ = true;
    last_left_counts_ = left_counts;
    last_right_counts_ = right_counts;
    return;
  }
  const BodyDelta delta =
      body_delta(counts_to_m(left_counts - last_left_counts_),
                 counts_to_m(right_counts - last_right_counts_), params_.wheel_base_m);
  last_left_counts_ = left_counts;
  last_right_counts_ = right_counts;
  pose_ = integrate_pose(pose_, delta.ds_m, delta.dphi_rad, params_.method);
  if (dt_s > 0.0) {
    linear_m_s_ = delta.ds_m / dt_s;
    angular_rad_s_ = delta.dphi_rad / dt_s;
  }
}

void Odometry::reset(const Pose2D& pose) {
  pose_ = pose;
  initialised_ = false;
  linear_m_s_ = 0.0;
  angular_rad_s_ = 0.0;
}

}  // namespace ddsbot::core
