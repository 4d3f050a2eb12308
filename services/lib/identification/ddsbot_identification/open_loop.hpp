// The first-order motor (course §3.1) driven open loop by a recorded voltage:
// the model sysid fits, and the curve a plot lays over the measurement.
#pragma once

#include <vector>

#include "ddsbot_core/motor_model.hpp"
#include "ddsbot_identification/series.hpp"

namespace ddsbot::sysid {

struct OpenLoopResponse {
  std::vector<double> position_rad;    // at each t_s[i], starting from 0
  std::vector<double> velocity_rad_s;  // at each t_s[i]
};

// The exact piecewise solution (core::advance_zoh) with voltage_v[i] held on
// (t_s[i-1] + delay_s, t_s[i] + delay_s]: the hardware applies a command a
// little after its sample. Before t_s[0] + delay_s voltage_v[0] holds, and
// the wheel starts at t_s[0] in its steady state K*voltage_v[0] (at rest for
// the usual 0 V start).
OpenLoopResponse simulate_response(const core::MotorParams& motor, double delay_s,
                                   const std::vector<double>& t_s,
                                   const std::vector<double>& voltage_v);

// The model velocity at each sample time, driven by series.voltage_v.
std::vector<double> simulate_open_loop(const core::MotorParams& motor, double delay_s,
                                       const WheelSeries& series);

}  // namespace ddsbot::sysid
