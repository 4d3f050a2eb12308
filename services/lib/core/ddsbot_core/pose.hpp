#pragma once

namespace ddsbot::core {

// Planar pose, world frame; phi counter-clockwise from x, unwrapped.
struct Pose2D {
  double x_m = 0.0;
  double y_m = 0.0;
  double phi_rad = 0.0;
};

enum class IntegrationMethod {
  exact,  // constant-curvature arc per step; midpoint (RK2) when nearly straight
  euler,  // course §4.1: heading at the start of the step
};

// Moves a pose by a travelled distance ds_m and a heading change dphi_rad.
// exact:  x += ds/dphi * (sin(phi + dphi) - sin(phi)),  y -= ds/dphi * (cos(phi + dphi) - cos(phi))
//         and, for |dphi| < 1e-6, the second-order Runge-Kutta (midpoint) step
//         x += ds*cos(phi + dphi/2), whose error there is below double rounding.
// euler:  x += ds*cos(phi), y += ds*sin(phi).
Pose2D integrate_pose(const Pose2D& pose, double ds_m, double dphi_rad, IntegrationMethod method);

// Distance and heading change for wheel travel dl_m, dr_m on a wheel base b:
// ds = (dl + dr)/2, dphi = (dr - dl)/b. The course's distance form writes
// (dl - dr)/b, which contradicts its own phi' = (vr - vl)/b; we follow the
// differential equation, counter-clockwise positive.
struct BodyDelta {
  double ds_m;
  double dphi_rad;
};
BodyDelta body_delta(double left_m, double right_m, double wheel_base_m);

}  // namespace ddsbot::core
