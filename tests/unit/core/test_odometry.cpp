// Dead reckoning from absolute encoder counts: straight line, spin in place
// and circular arc against their closed forms, exact versus Euler integration.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdint>

#include "ddsbot_core/odometry.hpp"
#include "ddsbot_core/pose.hpp"

namespace {

using ddsbot::core::body_delta;
using ddsbot::core::integrate_pose;
using ddsbot::core::IntegrationMethod;
using ddsbot::core::Odometry;
using ddsbot::core::Pose2D;
using ddsbot::core::RobotParams;

constexpr double kPi = 3.14159265358979323846;
constexpr double kR = 0.035;
constexpr double kB = 0.20;
constexpr int kCpr = 3200;
constexpr double kCountM = 2.0 * kPi / kCpr * kR;  // one count at the tyre: 6.8722339e-5 m
constexpr double kDt = 0.01;

RobotParams robot() {
  RobotParams p;
  p.wheel_radius_m = kR;
  p.wheel_base_m = kB;
  p.counts_per_rev = kCpr;
  return p;
}

// Feeds `ticks` updates with constant per-tick increments (after the first,
// recording-only update at counts 0, 0).
Pose2D drive(IntegrationMethod method, std::int64_t dl, std::int64_t dr, int ticks) {
  Odometry odo(robot(), method);
  odo.update(0, 0, kDt);
  for (int k = 1; k <= ticks; ++k) odo.update(dl * k, dr * k, kDt);
  return odo.pose();
}

TEST(Odometry, FirstUpdateOnlyRecordsTheCounts) {
  Odometry odo(robot(), IntegrationMethod::exact);
  EXPECT_FALSE(odo.initialised());
  odo.update(1000, -500, kDt);  // arbitrary starting counts are not motion
  EXPECT_TRUE(odo.initialised());
  EXPECT_EQ(odo.pose().x_m, 0.0);
  EXPECT_EQ(odo.pose().y_m, 0.0);
  EXPECT_EQ(odo.pose().phi_rad, 0.0);
  // Then 100 counts on both wheels: x = 100*6.8722339e-5 = 6.8722339e-3 m.
  odo.update(1100, -400, kDt);
  EXPECT_NEAR(odo.pose().x_m, 100.0 * kCountM, 1e-15);
  EXPECT_NEAR(odo.pose().x_m, 6.8722339297e-3, 1e-12);
}

TEST(Odometry, StraightLine) {
  for (IntegrationMethod method : {IntegrationMethod::exact, IntegrationMethod::euler}) {
    // Both wheels N = 3200 counts (one revolution) in one update:
    // x = N*2*pi/3200*r = 2*pi*0.035 = 0.21991148575 m, y = 0, phi = 0.
    Odometry odo(robot(), method);
    odo.update(0, 0, kDt);
    odo.update(3200, 3200, kDt);
    EXPECT_NEAR(odo.pose().x_m, 0.21991148575, 1e-11);
    EXPECT_EQ(odo.pose().y_m, 0.0);
    EXPECT_EQ(odo.pose().phi_rad, 0.0);
    // Twist of that update: v = 0.2199/0.01 = 21.99 m/s, omega = 0.
    EXPECT_NEAR(odo.linear_m_s(), 21.991148575, 1e-9);
    EXPECT_EQ(odo.angular_rad_s(), 0.0);
  }
}

TEST(Odometry, SpinInPlace) {
  for (IntegrationMethod method : {IntegrationMethod::exact, IntegrationMethod::euler}) {
    // Left -N, right +N, N = 400 counts in 100 ticks of 4:
    // phi = 2*N*(2*pi/3200)*r/b = 2*400*6.8722339e-5/0.2 = 0.27488935719 rad, x = y = 0.
    const Pose2D pose = drive(method, -4, 4, 100);
    EXPECT_NEAR(pose.phi_rad, 0.27488935719, 1e-11);
    // ds = 0 every tick: no translation at all (only rounding).
    EXPECT_NEAR(pose.x_m, 0.0, 1e-15);
    EXPECT_NEAR(pose.y_m, 0.0, 1e-15);
  }
}

TEST(Odometry, HeadingIsCounterClockwisePositiveWhenTheRightWheelGoesFarther) {
  Odometry odo(robot(), IntegrationMethod::exact);
  odo.update(0, 0, kDt);
  odo.update(100, 300, kDt);
  // phi = (dr - dl)/b = (300 - 100)*6.8722339e-5/0.2 = 0.068722339 rad > 0.
  // The course's distance form (dl - dr)/b would give -0.0687: the opposite sign.
  EXPECT_NEAR(odo.pose().phi_rad, 200.0 * kCountM / kB, 1e-15);
  EXPECT_GT(odo.pose().phi_rad, 0.0);
  EXPECT_NEAR(odo.angular_rad_s(), 6.8722339297, 1e-9);  // 0.068722339/0.01
  // Turning left while driving forward moves the robot to +y.
  EXPECT_GT(odo.pose().y_m, 0.0);
  const auto delta = body_delta(0.1, 0.3, kB);
  EXPECT_NEAR(delta.dphi_rad, (0.3 - 0.1) / 0.2, 1e-15);  // +1 rad
  EXPECT_NEAR(delta.ds_m, 0.2, 1e-15);
}

// Arc: dl = 10, dr = 30 counts per tick.
//   ds   = (10 + 30)/2 * 6.8722339e-5 = 1.37444679e-3 m per tick
//   dphi = (30 - 10) * 6.8722339e-5/0.2 = 6.8722339e-3 rad per tick
//   R    = b/2*(dr + dl)/(dr - dl) = 0.1*40/20 = 0.2 m
// After n = 200 ticks phi = 1.37444679 rad (78.75 deg).
constexpr double kArcRadius = 0.2;

TEST(Odometry, ExactIntegrationStaysOnTheCircle) {
  const int n = 200;
  const Pose2D pose = drive(IntegrationMethod::exact, 10, 30, n);
  const double phi = n * 20.0 * kCountM / kB;
  EXPECT_NEAR(phi, 1.37444678595, 1e-10);
  EXPECT_NEAR(pose.phi_rad, phi, 1e-12);
  // Each exact step lands on the circle, so the end point is the closed form;
  // 200 steps of rounding on 0.2 m values: 1e-9 is generous.
  EXPECT_NEAR(pose.x_m, kArcRadius * std::sin(phi), 1e-9);
  EXPECT_NEAR(pose.y_m, kArcRadius * (1.0 - std::cos(phi)), 1e-9);
  // By hand: 0.2*sin(1.37444679) = 0.2*0.98078528 = 0.19615706, 0.2*(1 - 0.19509032) = 0.16098194.
  EXPECT_NEAR(pose.x_m, 0.196157056, 1e-8);
  EXPECT_NEAR(pose.y_m, 0.160981936, 1e-8);
}

// Euler: x += ds*cos(phi_k), y += ds*sin(phi_k) with phi_k = k*d, k = 0..n-1.
// In complex form z_n = ds*sum e^(i k d) = ds*(e^(i n d) - 1)/(e^(i d) - 1), and
// since ds = R*d and e^(i d) - 1 = 2i*sin(d/2)*e^(i d/2):
//   z_euler = z_exact * (d/2)/sin(d/2) * e^(-i d/2),  z_exact = -i R (e^(i Phi) - 1).
// The Euler end point is the true one turned back by d/2 (and stretched by
// 1 + d^2/24): error |z_exact|*d/2 + O(d^2) = R*d*sin(Phi/2): first order in d.
std::complex<double> euler_closed_form(double d, double big_phi) {
  const std::complex<double> i(0.0, 1.0);
  const std::complex<double> exact = -i * kArcRadius * (std::exp(i * big_phi) - 1.0);
  return exact * (0.5 * d / std::sin(0.5 * d)) * std::exp(-i * 0.5 * d);
}

TEST(Odometry, EulerIntegrationMatchesItsClosedFormAndIsFirstOrder) {
  const int n = 200;
  const double d = 20.0 * kCountM / kB;  // 6.8722339e-3 rad per tick
  const double big_phi = n * d;
  const Pose2D coarse = drive(IntegrationMethod::euler, 10, 30, n);
  const std::complex<double> predicted = euler_closed_form(d, big_phi);
  EXPECT_NEAR(coarse.x_m, predicted.real(), 1e-9);
  EXPECT_NEAR(coarse.y_m, predicted.imag(), 1e-9);
  EXPECT_NEAR(coarse.phi_rad, big_phi, 1e-12);  // the heading itself is exact

  // Error against the circle: R*d*sin(Phi/2) = 0.2*6.8722339e-3*sin(0.68722339)
  // = 1.37444679e-3*0.63439328 = 8.7194e-4 m (first order; the O(d^2) rest is ~1e-6 of it).
  const double coarse_error = std::hypot(coarse.x_m - kArcRadius * std::sin(big_phi),
                                         coarse.y_m - kArcRadius * (1.0 - std::cos(big_phi)));
  EXPECT_NEAR(coarse_error, kArcRadius * d * std::sin(0.5 * big_phi), 1e-8);
  EXPECT_NEAR(coarse_error, 8.7194e-4, 1e-7);

  // Half the step (5 and 15 counts per tick, twice the ticks: same circle, same
  // Phi): the error halves, to 4.3597e-4 m.
  const Pose2D fine = drive(IntegrationMethod::euler, 5, 15, 2 * n);
  const double fine_error = std::hypot(fine.x_m - kArcRadius * std::sin(big_phi),
                                       fine.y_m - kArcRadius * (1.0 - std::cos(big_phi)));
  EXPECT_NEAR(fine_error, 0.5 * kArcRadius * d * std::sin(0.5 * big_phi), 1e-8);
  // Ratio 2 up to the relative O(d^2) correction of the first-order term
  // (d^2 = 4.7e-5): within 1e-3.
  EXPECT_NEAR(coarse_error / fine_error, 2.0, 1e-3);

  // And exact integration is unaffected by the step size (same end point, 1e-9).
  const Pose2D exact_fine = drive(IntegrationMethod::exact, 5, 15, 2 * n);
  EXPECT_NEAR(exact_fine.x_m, kArcRadius * std::sin(big_phi), 1e-9);
  EXPECT_NEAR(exact_fine.y_m, kArcRadius * (1.0 - std::cos(big_phi)), 1e-9);
}

TEST(Odometry, ResumeContinuesFromAPoseReachedAtGivenCounts) {
  // A restarted estimator gets its predecessor's last pose and the counts it
  // was computed from; the next update measures motion from those counts.
  Odometry odo(robot(), IntegrationMethod::exact);
  odo.resume(Pose2D{1.0, 2.0, 0.5 * kPi}, 700, 700);
  EXPECT_TRUE(odo.initialised());
  EXPECT_EQ(odo.left_counts(), 700);
  EXPECT_EQ(odo.linear_m_s(), 0.0);
  odo.update(800, 800, kDt);  // 100 counts straight ahead, heading +y
  // x stays 1 (cos(pi/2) ~ 6e-17), y = 2 + 100*6.8722339e-5 = 2.0068722339.
  EXPECT_NEAR(odo.pose().x_m, 1.0, 1e-15);
  EXPECT_NEAR(odo.pose().y_m, 2.0068722339, 1e-10);
  EXPECT_DOUBLE_EQ(odo.pose().phi_rad, 0.5 * kPi);
  // Speed over the tick: 6.8722339e-3 m / 0.01 s.
  EXPECT_NEAR(odo.linear_m_s(), 0.68722339297, 1e-10);
}

TEST(PoseIntegration, ExactQuarterCircleInOneStep) {
  // ds = pi/2*R with R = 1, dphi = pi/2 from the origin facing +x: lands on (1, 1).
  const Pose2D end = integrate_pose(Pose2D{}, 0.5 * kPi, 0.5 * kPi, IntegrationMethod::exact);
  EXPECT_NEAR(end.x_m, 1.0, 1e-15);
  EXPECT_NEAR(end.y_m, 1.0, 1e-15);
  // Euler in one step: (pi/2, 0).
  const Pose2D euler = integrate_pose(Pose2D{}, 0.5 * kPi, 0.5 * kPi, IntegrationMethod::euler);
  EXPECT_NEAR(euler.x_m, 0.5 * kPi, 1e-15);
  EXPECT_EQ(euler.y_m, 0.0);
}

TEST(PoseIntegration, NearlyStraightStepUsesTheMidpointHeading) {
  // |dphi| = 1e-7 < 1e-6: x += ds*cos(phi + dphi/2). ds = 1, phi = 0:
  // y = sin(5e-8) = 5e-8 (the exact arc gives R*(1 - cos dphi) = 1e7*5e-15 = 5e-8 too).
  const Pose2D end = integrate_pose(Pose2D{}, 1.0, 1e-7, IntegrationMethod::exact);
  // Tolerance: sin(x) = x - x^3/6, 2e-23 below 5e-8.
  EXPECT_NEAR(end.y_m, 5e-8, 1e-20);
  EXPECT_NEAR(end.x_m, 1.0, 1e-14);
  EXPECT_DOUBLE_EQ(end.phi_rad, 1e-7);
}

}  // namespace
