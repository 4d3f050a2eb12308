// Dead reckoning from encoder counts, seed section 4.1. No framework in here:
// feed it the two wheels' absolute counts of one tick and the tick length.
#pragma once

#include <cstdint>

#include "ddsbot_core/pose.hpp"

namespace ddsbot::core {

struct OdometryParams {
  double wheel_radius_m = 0.035;
  double wheel_base_m = 0.20;
  int counts_per_rev = 3200;
  IntegrationMethod method = IntegrationMethod::exact;
};

class Odometry {
 public:
  explicit Odometry(const OdometryParams& params);

  // The first call only records the counts: motion is measured from there.
  void update(std::int64_t left_counts, std::int64_t right_counts, double dt_s);
  void reset(const Pose2D& pose = {});

  const Pose2D& pose() const { return pose_; }
  double linear_m_s() const { return linear_m_s_; }
  double angular_rad_s() const { return angular_rad_s_; }
  bool initialised() const { return initialised_; }

 private:
  double counts_to_m(std::int64_t counts) const;

  OdometryParams params_;
  Pose2D pose_;
  bool initialised_ = false;
  std::int64_t last_left_counts_ = 0;
  std::int64_t last_right_counts_ = 0;
  double linear_m_s_ = 0.0;
  double angular_rad_s_ = 0.0;
};

}  // namespace ddsbot::core
