// The least-squares fit behind identify(): the position model's residuals,
// plain or weighted by the measurement noise's correlation, minimised by
// Levenberg-Marquardt (Eigen's unsupported module).
#pragma once

#include <Eigen/Dense>
#include <optional>

#include "ddsbot_core/motor_model.hpp"
#include "ddsbot_identification/series.hpp"

namespace ddsbot::sysid {

struct Parameters {
  core::MotorParams motor;
  double delay_s = 0.0;
};

// How the position measurement's noise is correlated, from the first fit's
// residuals. Two sources: quantization, white on the position (variance
// white_rad2: one count of 2*pi/3200 rad uniform gives q^2/12), and noise on
// the speed (the course's band-limited white noise, or a wheel that wobbles),
// which sums into a random walk on the position (variance walk_rad2 per
// sample). On the increments d_i = p_i - p_{i-1} the walk is white and the
// quantization a first difference, so their covariance is tridiagonal:
//   walk + 2*white on the diagonal, -white beside it.
// Weighting the fit by its inverse (generalized least squares) is what lets
// a noisy simulation come out as well as the quantized-only hardware: plain
// least squares on positions treats a random walk's drift as model error,
// and sigma wandered by 3 % (7 % at sigma = 15) over 40 noise seeds.
struct NoiseModel {
  double walk_rad2 = 0.0;
  double white_rad2 = 0.0;
};

struct Fit {
  Parameters params;
  Eigen::VectorXd std;  // of K, sigma and (when fitted) the delay in s
};

// From `start`; the delay is fitted, or held at start.delay_s. Without a
// noise model, plain least squares on positions with a free offset.
Fit fit(const WheelSeries& series, double dt_s, const Parameters& start, bool fit_delay,
        const std::optional<NoiseModel>& noise);

// The noise a fit's residuals show.
NoiseModel estimate_noise(const WheelSeries& series, const Parameters& fitted);

}  // namespace ddsbot::sysid
