// The odometry's covariance for ROS 2: the closed forms of
// odometry_covariance.hpp worked by hand for the course robot, and the
// quantization variance checked against a simulation of the counts.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ddsbot_core/odometry_covariance.hpp"

namespace {

using ddsbot::core::Covariance6;
using ddsbot::core::kFixedVariance;
using ddsbot::core::OdometryCovariance;
using ddsbot::core::RobotParams;

RobotParams course_robot() {
  RobotParams p;
  p.wheel_radius_m = 0.035;
  p.wheel_base_m = 0.20;
  p.counts_per_rev = 3200;
  return p;
}

double at(const Covariance6& c, int row, int column) {
  return c[static_cast<std::size_t>(row * 6 + column)];
}

// q = 2 pi 0.035 / 3200 = 6.8722339e-5 m
// var_s = q^2 / 12 = 4.7227599e-9 / 12 = 3.9356333e-10 m^2
// var_phi = 2 var_s / b^2 = 7.8712665e-10 / 0.04 = 1.9678166e-8 rad^2
TEST(OdometryCovariance, TheQuantizationOfTheCourseRobotsEncoders) {
  const OdometryCovariance covariance(course_robot(), 0.01);
  EXPECT_NEAR(covariance.travel_variance_m2(), 3.9356333e-10, 1e-16);
  EXPECT_NEAR(covariance.heading_variance_rad2(), 1.9678166e-8, 1e-14);
}

// At (x, y) = (0.3, 0.4): p_perp = (-0.4, 0.3)
//   xx = var_s/2 + var_phi 0.16 = 1.9678166e-10 + 3.1485066e-9 = 3.3452883e-9
//   yy = var_s/2 + var_phi 0.09 = 1.9678166e-10 + 1.7710350e-9 = 1.9678166e-9
//   xy = var_phi (-0.4)(0.3) = -2.3613800e-9
//   x-yaw = var_phi (-0.4) = -7.8712665e-9, y-yaw = var_phi 0.3 = 5.9034499e-9
TEST(OdometryCovariance, ThePoseGrowsWithTheHeadingsLeverAcrossTheDistance) {
  const Covariance6 c = OdometryCovariance(course_robot(), 0.01).pose(0.3, 0.4);
  EXPECT_NEAR(at(c, 0, 0), 3.3452883e-9, 1e-15);
  EXPECT_NEAR(at(c, 1, 1), 1.9678166e-9, 1e-15);
  EXPECT_NEAR(at(c, 0, 1), -2.3613800e-9, 1e-15);
  EXPECT_NEAR(at(c, 0, 5), -7.8712665e-9, 1e-15);
  EXPECT_NEAR(at(c, 1, 5), 5.9034499e-9, 1e-15);
  EXPECT_NEAR(at(c, 5, 5), 1.9678166e-8, 1e-14);
  for (int row = 0; row < 6; ++row) {
    for (int column = 0; column < 6; ++column) EXPECT_EQ(at(c, row, column), at(c, column, row));
  }
  for (int fixed : {2, 3, 4}) EXPECT_EQ(at(c, fixed, fixed), kFixedVariance);
  EXPECT_EQ(at(c, 2, 0), 0.0);
}

// At the start only the travel's own quantization is left.
TEST(OdometryCovariance, AtTheStartOnlyTheTravelsQuantization) {
  const Covariance6 c = OdometryCovariance(course_robot(), 0.01).pose(0.0, 0.0);
  EXPECT_NEAR(at(c, 0, 0), 1.9678166e-10, 1e-16);
  EXPECT_EQ(at(c, 0, 1), 0.0);
  EXPECT_EQ(at(c, 0, 5), 0.0);
}

// var_wheel = 2 var_s / dt^2 = 7.8712665e-10 / 1e-4 = 7.8712665e-6 (m/s)^2
// var_v = var_wheel / 2 = 3.9356333e-6; var_w = 2 var_wheel / 0.04 = 3.9356333e-4
TEST(OdometryCovariance, TheTwistFromTwoCountsAPeriodApart) {
  const Covariance6 c = OdometryCovariance(course_robot(), 0.01).twist();
  EXPECT_NEAR(at(c, 0, 0), 3.9356333e-6, 1e-12);
  EXPECT_NEAR(at(c, 5, 5), 3.9356333e-4, 1e-10);
  EXPECT_EQ(at(c, 1, 1), kFixedVariance);
  EXPECT_EQ(at(c, 0, 5), 0.0);
}

// var_s = q^2/12 is the variance of a travel cut to whole counts: simulate
// travels spread over many counts, cut them, and compare.
TEST(OdometryCovariance, TheTravelVarianceIsThatOfCountsCutToWholeCounts) {
  const RobotParams robot = course_robot();
  const double count_m = 2.0 * M_PI * robot.wheel_radius_m / robot.counts_per_rev;
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> travel(0.0, 1000.0 * count_m);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double s = travel(random);
    const double error = s - std::floor(s / count_m) * count_m;
    sum += error;
    sum2 += error * error;
  }
  const double variance = sum2 / n - (sum / n) * (sum / n);
  EXPECT_NEAR(variance, OdometryCovariance(robot, 0.01).travel_variance_m2(),
              0.01 * variance);  // 200 000 samples: the estimate within about 0.5 %
}

}  // namespace
