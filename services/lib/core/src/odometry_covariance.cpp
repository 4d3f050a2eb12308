#include "ddsbot_core/odometry_covariance.hpp"

#include <cmath>

namespace ddsbot::core {

namespace {

// Rows and columns of (x, y, z, roll, pitch, yaw) that the odometry measures.
constexpr int kX = 0, kY = 1, kYaw = 5;

constexpr std::size_t at(int row, int column) { return static_cast<std::size_t>(row * 6 + column); }

Covariance6 fixed_diagonal() {
  Covariance6 c{};
  for (int i = 0; i < 6; ++i) c[at(i, i)] = kFixedVariance;
  return c;
}

}  // namespace

OdometryCovariance::OdometryCovariance(const RobotParams& robot, double dt_s)
    : wheel_base_m_(robot.wheel_base_m) {
  const double count_m = 2.0 * M_PI * robot.wheel_radius_m / robot.counts_per_rev;
  travel_variance_m2_ = count_m * count_m / 12.0;
  heading_variance_ = 2.0 * travel_variance_m2_ / (wheel_base_m_ * wheel_base_m_);
  wheel_speed_variance_ = 2.0 * travel_variance_m2_ / (dt_s * dt_s);
}

Covariance6 OdometryCovariance::pose(double x_m, double y_m) const {
  Covariance6 c = fixed_diagonal();
  const double px = -y_m, py = x_m;  // p_perp
  c[at(kX, kX)] = travel_variance_m2_ / 2.0 + heading_variance_ * px * px;
  c[at(kY, kY)] = travel_variance_m2_ / 2.0 + heading_variance_ * py * py;
  c[at(kX, kY)] = c[at(kY, kX)] = heading_variance_ * px * py;
  c[at(kX, kYaw)] = c[at(kYaw, kX)] = heading_variance_ * px;
  c[at(kY, kYaw)] = c[at(kYaw, kY)] = heading_variance_ * py;
  c[at(kYaw, kYaw)] = heading_variance_;
  return c;
}

Covariance6 OdometryCovariance::twist() const {
  Covariance6 c = fixed_diagonal();
  c[at(kX, kX)] = wheel_speed_variance_ / 2.0;
  c[at(kYaw, kYaw)] = 2.0 * wheel_speed_variance_ / (wheel_base_m_ * wheel_base_m_);
  return c;
}

}  // namespace ddsbot::core
