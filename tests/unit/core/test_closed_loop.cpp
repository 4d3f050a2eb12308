// The course's closed velocity loop, built from core pieces: VelocityController
// feeding DiffDrivePlant, measured by the plant's true velocity (no encoder
// quantization). P control settles at K*Kp/(1 + K*Kp) of the setpoint.
#include <gtest/gtest.h>

#include <cmath>

#include "ddsbot_core/diff_drive_plant.hpp"
#include "ddsbot_core/velocity_controller.hpp"

namespace {

using ddsbot::core::DiffDrivePlant;
using ddsbot::core::PerWheel;
using ddsbot::core::RobotParams;
using ddsbot::core::Side;
using ddsbot::core::SimulationParams;
using ddsbot::core::VelocityController;
using ddsbot::core::VelocityControllerParams;

constexpr double kK = 2.2;
constexpr double kSigma = 5.0;
constexpr double kKp = 2.0;
constexpr double kDt = 0.01;
constexpr double kSetpoint = 1.0;

// pwm_max = 1'000'000: one step is 7.8e-6 V, the rounding error at most
// 3.9e-6 V. A constant voltage error d moves the P loop's steady state by
// K*d/(1 + K*Kp) <= 2.2*3.9e-6/5.4 = 1.6e-6 rad/s, far below the 1e-4 tolerance.
RobotParams fine_pwm_robot() {
  RobotParams p;
  for (Side side : {Side::left, Side::right}) p.motors[side] = {kK, kSigma};
  p.pwm = {7.8, 1'000'000};
  p.wheel_radius_m = 0.035;
  p.wheel_base_m = 0.20;
  p.counts_per_rev = 3200;
  p.sample_period_s = kDt;
  return p;
}

VelocityControllerParams controller(double ki, double ff) {
  VelocityControllerParams c;
  c.kp_v_s_per_rad = kKp;
  c.ki_v_per_rad = ki;
  c.feedforward_v_s_per_rad = ff;
  c.limit_v = 7.8;
  return c;
}

// No noise, no delay, the robot's own motors: one pose step per tick.
SimulationParams one_substep() {
  SimulationParams s;
  s.ground_truth_substeps = 1;
  return s;
}

// Runs both wheels for `ticks` ticks; the left wheel's true speed afterwards.
double run_loop(const VelocityControllerParams& params, int ticks) {
  DiffDrivePlant plant(fine_pwm_robot(), one_substep());
  PerWheel<VelocityController> controllers{
      {VelocityController(params), VelocityController(params)}};
  for (int i = 0; i < ticks; ++i) {
    PerWheel<double> u;
    for (Side side : {Side::left, Side::right}) {
      u[side] = controllers[side].update(kSetpoint, plant.reading(side).true_velocity_rad_s, kDt);
    }
    plant.step(u);
  }
  return plant.reading(Side::left).true_velocity_rad_s;
}

TEST(ClosedLoop, DiscreteFixedPointIsKKpOverOnePlusKKp) {
  // Sampled loop: u_k = Kp*(r - w_k) held for dt, so
  //   w_{k+1} = a*w_k + (1 - a)*K*Kp*(r - w_k),  a = e^(-sigma*dt) = e^-0.05 = 0.951229424501.
  // Fixed point: w*(1 - a) = (1 - a)*K*Kp*(r - w*)  =>  w* = K*Kp/(1 + K*Kp)*r = 4.4/5.4*r
  // = 0.814814814815 r, independent of a. The error contracts by
  //   a - (1 - a)*K*Kp = 0.951229424501 - 0.048770575499*4.4 = 0.951229424501 - 0.214590532197
  //   = 0.736638892304 per step, so after 500 steps it is 0.7366^500 ~ 1e-66: gone.
  const double a = std::exp(-0.05);
  EXPECT_NEAR(a - (1.0 - a) * kK * kKp, 0.736638892304, 1e-12);
  double w = 0.0;
  for (int k = 0; k < 500; ++k) w = a * w + (1.0 - a) * kK * kKp * (kSetpoint - w);
  EXPECT_NEAR(w, 4.4 / 5.4, 1e-12);
  EXPECT_NEAR(4.4 / 5.4, 0.814814814815, 1e-12);
}

TEST(ClosedLoop, PControlSettlesAtKKpOverOnePlusKKpOfSetpoint) {
  // 5 s = 500 ticks at setpoint 1 rad/s: w = 4.4/5.4 = 0.8148148 (see above).
  // Tolerance 1e-4: PWM rounding contributes <= 1.6e-6 rad/s, the transient ~1e-66.
  EXPECT_NEAR(run_loop(controller(0.0, 0.0), 500), 4.4 / 5.4, 1e-4);
}

TEST(ClosedLoop, PControlFollowsTheDiscreteRecurrenceTickByTick) {
  // The plant is exact ZOH, so each tick must match the recurrence above. The
  // per-tick voltage rounding (<= 3.9e-6 V) changes w by at most
  // K*(1 - a)*3.9e-6 = 4.2e-7 rad/s per tick; the errors contract by 0.737,
  // so they stay below 4.2e-7/(1 - 0.737) = 1.6e-6 rad/s: tolerance 2e-6.
  DiffDrivePlant plant(fine_pwm_robot(), one_substep());
  VelocityController c(controller(0.0, 0.0));
  const double a = std::exp(-0.05);
  double w = 0.0;
  for (int k = 0; k < 100; ++k) {
    const double u = c.update(kSetpoint, plant.reading(Side::left).true_velocity_rad_s, kDt);
    PerWheel<double> v;
    v[Side::left] = u;
    v[Side::right] = 0.0;
    plant.step(v);
    w = a * w + (1.0 - a) * kK * kKp * (kSetpoint - w);
    ASSERT_NEAR(plant.reading(Side::left).true_velocity_rad_s, w, 2e-6) << "tick " << k + 1;
  }
  // First tick by hand: u = 2 V, w_1 = (1 - a)*K*2 = 0.048770575499*4.4 = 0.214590532 rad/s.
  // 2 V itself becomes duty round(1e6*2/7.8) = round(256410.26) = 256410, i.e.
  // 7.8*256410/1e6 = 1.999998 V: 2.0e-6 V low, w_1 lower by 0.0488*2.2*2.0e-6 = 2.2e-7:
  // tolerance 3e-7 (one PWM step would be 0.0488*2.2*7.8e-6 = 8.4e-7).
  DiffDrivePlant fresh(fine_pwm_robot(), one_substep());
  PerWheel<double> two_volts;
  two_volts[Side::left] = 2.0;
  fresh.step(two_volts);
  EXPECT_NEAR(fresh.reading(Side::left).true_velocity_rad_s, 0.214590532197, 3e-7);
  EXPECT_NEAR(fresh.reading(Side::left).applied_voltage_v, 7.8 * 256410.0 / 1e6, 1e-15);
}

TEST(ClosedLoop, FeedforwardOneOverKRemovesTheSteadyStateError) {
  // u = r/K + Kp*(r - w). At rest w = K*u = r + K*Kp*(r - w)  =>  w = r.
  // Error contraction per tick as above (0.737), so 5 s is plenty; tolerance as for P.
  EXPECT_NEAR(run_loop(controller(0.0, 1.0 / kK), 500), kSetpoint, 1e-4);
}

TEST(ClosedLoop, IntegralActionRemovesTheSteadyStateError) {
  // With an integrator the only fixed point has e = 0: w = r. ki = 5 V/rad, in
  // continuous time: s*(s + sigma) + K*sigma*(Kp*s + ki) = s^2 + 27 s + 55, poles
  // (-27 +/- sqrt(729 - 220))/2 = -2.22 and -24.78 1/s (dt = 0.01 s is fine for
  // both). After 10 s the residue is ~ e^-22 of the step: tolerance 1e-4 (PWM as above).
  EXPECT_NEAR(run_loop(controller(5.0, 0.0), 1000), kSetpoint, 1e-4);
}

}  // namespace
