// How uncertain the encoder odometry is, for the covariances ROS 2 consumers
// (an EKF, Nav2) read from nav_msgs/Odometry. Derived from what limits the
// estimate here: the encoders' quantization, under the model's assumptions
// (no slip, a planar robot). Slip and a mis-measured radius or base are not
// in it: they depend on the floor, and are the user's to add.
//
//   q          = 2 pi r / N        one count of wheel travel, m
//   var_s      = q^2 / 12          one wheel's travel: its counts cut it to a
//                                  whole count, an error uniform over q
//   var_phi    = 2 var_s / b^2     phi = (s_r - s_l) / b
//   pose x, y  = var_s / 2 I + var_phi p_perp p_perp^T,  p_perp = (-y, x)
//   cov(xy, phi) = var_phi p_perp
//
// The x, y term: the travel s = (s_l + s_r) / 2 (variance var_s / 2, in
// every direction to stay simple), and the heading error: were the heading
// off by the same d_phi all along, the whole path would be turned by d_phi
// about the start, which moves the position by d_phi p_perp. A heading error
// that varies along the path moves it less (Cauchy-Schwarz), so this bounds it.
//
//   twist: a wheel's speed is the difference of two counts over dt:
//   var_wheel = 2 var_s / dt^2 (m/s)^2
//   var_v     = var_wheel / 2,   var_w = 2 var_wheel / b^2
//
// What the model fixes (z, roll, pitch, the lateral and vertical speeds and
// the roll and pitch rates: no slip on a plane) gets kFixedVariance: not 0,
// which would make the matrix singular for a filter that inverts it.
#pragma once

#include <array>

#include "ddsbot_core/robot.hpp"

namespace ddsbot::core {

// Row-major 6 x 6 over (x, y, z, roll, pitch, yaw), ROS 2's layout.
using Covariance6 = std::array<double, 36>;

inline constexpr double kFixedVariance = 1e-9;

class OdometryCovariance {
 public:
  // dt_s: the period the speeds are measured over (the sample period).
  OdometryCovariance(const RobotParams& robot, double dt_s);

  double travel_variance_m2() const { return travel_variance_m2_; }    // var_s
  double heading_variance_rad2() const { return heading_variance_; }  // var_phi

  // At the pose (x, y) from the start.
  Covariance6 pose(double x_m, double y_m) const;
  // In the robot's frame (ROS 2's twist is in child_frame_id).
  Covariance6 twist() const;

 private:
  double travel_variance_m2_;
  double heading_variance_;
  double wheel_speed_variance_;
  double wheel_base_m_;
};

}  // namespace ddsbot::core
