// System identification of the first-order motor (course §3.3), done by least
// squares instead of by eye: K, sigma and an input delay fitted to one
// wheel's step response.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "ddsbot_core/motor_model.hpp"
#include "ddsbot_identification/series.hpp"

namespace ddsbot::sysid {

struct IdentifyOptions {
  double battery_v = 0.0;  // > 0: a voltage at this limit is flagged as saturated
  bool fit_delay = true;   // false: the delay is held at fixed_delay_s
  double fixed_delay_s = 0.0;
  // The delay searched is [0, this many sample periods]: the hardware applies
  // a command a fraction of a period late, and a MATLAB recording may print
  // each voltage one sample early.
  double max_delay_samples = 3.0;
  std::size_t min_samples = 20;     // fewer: too short
  double min_time_constants = 3.0;  // after the step, or K is extrapolated
  double min_travel_rad = 0.05;     // less: the wheel never moved (26 counts at 3200/turn)
};

struct Identification {
  core::MotorParams motor;
  double gain_std{};   // one standard deviation of K, rad/(V*s)
  double sigma_std{};  // of sigma, 1/s
  double delay_s{};
  double delay_std_s{};           // 0 when the delay was held (fixed, or at a bound)
  double fit_percent{};           // MATLAB compare's NRMSE fit on position
  double velocity_fit_percent{};  // the same on the difference-quotient velocity
  double residual_rms_rad{};      // position residual
  std::size_t samples{};
  std::vector<std::string> warnings;
  bool usable = false;  // false: the numbers above do not describe the motor
};

// Least squares on the position residuals of the exact piecewise solution
// under the delayed zero-order-hold voltage (simulate_response), with a free
// position offset; Levenberg-Marquardt from Eigen. Throws
// std::invalid_argument when the series' columns differ in length.
Identification identify(const WheelSeries& series, const IdentifyOptions& options = {});

// 100*(1 - ||y - yhat|| / ||y - mean(y)||), as MATLAB's compare reports it.
double nrmse_fit_percent(const std::vector<double>& measured, const std::vector<double>& model);

}  // namespace ddsbot::sysid
