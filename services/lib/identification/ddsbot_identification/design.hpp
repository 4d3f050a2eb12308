// Controller design for the velocity loop (course §3.4), from the identified
// motors: the P gain the course asks for, or a PI that cancels the motor pole.
#pragma once

#include <string>
#include <vector>

#include "ddsbot_core/motor_model.hpp"
#include "ddsbot_core/side.hpp"
#include "ddsbot_identification/predict.hpp"

namespace ddsbot::sysid {

struct DesignSpec {
  // Course §3.4: a P loop's steady state within 20 % of the setpoint.
  double steady_state_fraction = 0.8;
  bool pi = false;
  // Kp is raised this much above the least that meets the fraction: K moves
  // with the battery (7.5 to 8.2 V, course §3.4, where the PWM assumes 7.8: -4 %
  // to +5 %) and with the fit's own error, and a loop exactly at the bound
  // misses it on the first low battery.
  double margin = 0.05;
  // PI only: the closed loop's time constant. 0: the one that keeps the P
  // proposal's Kp, hence the same gain from sensor noise to voltage.
  double pi_time_constant_s = 0.0;
};

// How the proposal does on one wheel (the gains are shared by both wheels,
// as in the config's controller section).
struct WheelDesign {
  double loop_gain{};              // K*Kp
  double steady_state_fraction{};  // P: K*Kp/(1 + K*Kp) of a constant setpoint; PI: 1
  double time_constant_s{};        // continuous closed loop: 1/(sigma*(1 + K*Kp)) for P
  // Sampled P loop measured at the tick (ZOH, a = exp(-sigma*dt)): the error
  // shrinks by a - (1 - a)*K*Kp per tick. Below 0 it alternates in sign
  // (ringing), at -1 the loop is unstable. NaN for PI.
  double contraction{};
};

struct Proposal {
  double kp_v_s_per_rad{};
  double ki_v_per_rad{};
  double kp_minimum_v_s_per_rad{};  // the least Kp meeting the fraction on both wheels
  core::PerWheel<WheelDesign> wheels;
  std::vector<std::string> reasoning;  // how the numbers came about, for the CLI to print
  std::vector<std::string> warnings;
};

Proposal propose(const core::PerWheel<core::MotorParams>& motors, double sample_period_s,
                 const DesignSpec& spec = {});

// What no proposal may be, whatever the spec asks for.
struct DesignLimits {
  double kp_max_v_s_per_rad{};  // the controller's declared ranges
  double ki_max_v_per_rad{};
};

// Why `proposal` cannot be used, one reason a line (empty: it can): its
// sampled P loop is unstable (a contraction per tick at or below -1), its
// predicted step without noise saturates the battery (or, for a PI loop,
// never settles), or a gain is outside its declared range. `quiet` is the proposal's predicted
// step without noise.
std::vector<std::string> refusals(const Proposal& proposal, const Prediction& quiet,
                                  bool pi, const DesignLimits& limits);

// The smallest number of at most two significant digits that is >= value:
// a gain a student types, and never below what was asked for.
double round_up_two_digits(double value);

}  // namespace ddsbot::sysid
