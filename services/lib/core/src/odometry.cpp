#include "ddsbot_core/odometry.hpp"

#include "ddsbot_core/encoder.hpp"

namespace ddsbot::core {

Odometry::Odometry(const RobotParams& robot, IntegrationMethod method)
    : wheel_radius_m_(robot.wheel_radius_m),
      wheel_base_m_(robot.wheel_base_m),
      counts_per_rev_(robot.counts_per_rev),
      method_(method) {}

double Odometry::counts_to_m(std::int64_t counts) const {
  return counts_to_rad(counts, counts_per_rev_) * wheel_radius_m_;
}

void Odometry::update(std::int64_t left_counts, std::int64_t right_counts, double dt_s) {
  if (!initialised_) {
    initialised_ = true;
    last_left_counts_ = left_counts;
    last_right_counts_ = right_counts;
    return;
  }
  const BodyDelta delta = body_delta(counts_to_m(left_counts - last_left_counts_),
                                     counts_to_m(right_counts - last_right_counts_), wheel_base_m_);
  last_left_counts_ = left_counts;
  last_right_counts_ = right_counts;
  pose_ = integrate_pose(pose_, delta.ds_m, delta.dphi_rad, method_);
  if (dt_s > 0.0) {
    linear_m_s_ = delta.ds_m / dt_s;
    angular_rad_s_ = delta.dphi_rad / dt_s;
  }
}

void Odometry::resume(const Pose2D& pose, std::int64_t left_counts, std::int64_t right_counts) {
  pose_ = pose;
  initialised_ = true;
  last_left_counts_ = left_counts;
  last_right_counts_ = right_counts;
  linear_m_s_ = 0.0;
  angular_rad_s_ = 0.0;
}

}  // namespace ddsbot::core
