// Dead reckoning from encoder counts, course section 4.1. No framework in here:
// feed it the two wheels' absolute counts of one tick and the tick length.
#pragma once

#include <cstdint>

#include "ddsbot_core/pose.hpp"
#include "ddsbot_core/robot.hpp"

namespace ddsbot::core {

class Odometry {
 public:
  Odometry(const RobotParams& robot, IntegrationMethod method);

  // The first call only records the counts: motion is measured from there.
  void update(std::int64_t left_counts, std::int64_t right_counts, double dt_s);
  // Continues from a pose that was reached at the given counts, as a
  // restarted estimator does with its predecessor's last output.
  void resume(const Pose2D& pose, std::int64_t left_counts, std::int64_t right_counts);

  const Pose2D& pose() const { return pose_; }
  double linear_m_s() const { return linear_m_s_; }
  double angular_rad_s() const { return angular_rad_s_; }
  bool initialised() const { return initialised_; }
  std::int64_t left_counts() const { return last_left_counts_; }
  std::int64_t right_counts() const { return last_right_counts_; }

 private:
  double counts_to_m(std::int64_t counts) const;

  double wheel_radius_m_;
  double wheel_base_m_;
  int counts_per_rev_;
  IntegrationMethod method_;
  Pose2D pose_;
  bool initialised_ = false;
  std::int64_t last_left_counts_ = 0;
  std::int64_t last_right_counts_ = 0;
  double linear_m_s_ = 0.0;
  double angular_rad_s_ = 0.0;
};

}  // namespace ddsbot::core
