#include "position_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unsupported/Eigen/LevenbergMarquardt>
#include <unsupported/Eigen/NumericalDiff>
#include <vector>

#include "ddsbot_identification/open_loop.hpp"

namespace ddsbot::sysid {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// sigma is fitted as log(sigma), which keeps it positive; these bounds (1e-3
// to 1e4 1/s) only keep a wild iterate from overflowing exp().
constexpr double kMinLogSigma = -6.9;
constexpr double kMaxLogSigma = 9.2;

// The Cholesky factor of that tridiagonal covariance is bidiagonal; applying
// its inverse costs O(n), where a dense GLS would cost O(n^3).
class Whitener {
 public:
  Whitener(const NoiseModel& noise, std::size_t size) : diagonal_(size), below_(size, 0.0) {
    const double d = noise.walk_rad2 + 2.0 * noise.white_rad2;
    const double o = -noise.white_rad2;
    for (std::size_t i = 0; i < size; ++i) {
      below_[i] = i == 0 ? 0.0 : o / diagonal_[i - 1];
      diagonal_[i] = std::sqrt(d - below_[i] * below_[i]);
    }
  }
  // z = L^-1 u, in place.
  void apply(Eigen::VectorXd& u) const {
    for (Eigen::Index i = 0; i < u.size(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      u[i] = (u[i] - (i == 0 ? 0.0 : below_[k] * u[i - 1])) / diagonal_[k];
    }
  }

 private:
  std::vector<double> diagonal_, below_;
};

// Parameters: K, log(sigma), and the delay in sample periods when it is
// fitted (units of order 1 suit the finite differences of NumericalDiff).
// Without a noise model the residuals are the positions' with the free
// offset projected out: for any K, sigma and delay the best offset is
// mean(y - model), so (model - mean(model)) - (y - mean(y)) has the same
// minimum with one parameter fewer (variable projection). With one, they are
// the whitened increments, in which the offset cancels.
struct PositionResiduals : Eigen::DenseFunctor<double> {
  PositionResiduals(const WheelSeries& series, double dt_s, bool fit_delay, double fixed_delay_s,
                    const std::optional<NoiseModel>& noise)
      : Eigen::DenseFunctor<double>(fit_delay ? 3 : 2,
                                    static_cast<int>(series.t_s.size()) - (noise ? 1 : 0)),
        series_(&series),
        dt_s_(dt_s),
        fit_delay_(fit_delay),
        fixed_delay_s_(fixed_delay_s),
        measured_mean_(mean(series.position_rad)) {
    if (noise) whitener_.emplace(*noise, series.t_s.size() - 1);
  }

  Parameters decode(const Eigen::VectorXd& x) const {
    Parameters p;
    p.motor.gain_rad_per_v_s = x[0];
    p.motor.sigma_per_s = std::exp(std::clamp(x[1], kMinLogSigma, kMaxLogSigma));
    p.delay_s = fit_delay_ ? x[2] * dt_s_ : fixed_delay_s_;
    return p;
  }

  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& r) const {
    const Parameters p = decode(x);
    const OpenLoopResponse model =
        simulate_response(p.motor, p.delay_s, series_->t_s, series_->voltage_v);
    const std::vector<double>& y = series_->position_rad;
    if (whitener_) {
      for (Eigen::Index i = 0; i < r.size(); ++i) {
        const auto k = static_cast<std::size_t>(i) + 1;
        r[i] = (model.position_rad[k] - model.position_rad[k - 1]) - (y[k] - y[k - 1]);
      }
      whitener_->apply(r);
      return 0;
    }
    const double model_mean = mean(model.position_rad);
    for (Eigen::Index i = 0; i < r.size(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      r[i] = (model.position_rad[k] - model_mean) - (y[k] - measured_mean_);
    }
    return 0;
  }

  static double mean(const std::vector<double>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  }

 private:
  const WheelSeries* series_;
  double dt_s_;
  bool fit_delay_;
  double fixed_delay_s_;
  double measured_mean_;
  std::optional<Whitener> whitener_;
};

}  // namespace

Fit fit(const WheelSeries& series, double dt_s, const Parameters& start, bool fit_delay,
        const std::optional<NoiseModel>& noise) {
  const PositionResiduals residuals(series, dt_s, fit_delay, start.delay_s, noise);
  Eigen::NumericalDiff<PositionResiduals> functor(residuals);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<PositionResiduals>> lm(functor);
  lm.setMaxfev(200);
  Eigen::VectorXd x(fit_delay ? 3 : 2);
  x[0] = start.motor.gain_rad_per_v_s;
  x[1] = std::log(start.motor.sigma_per_s);
  if (fit_delay) x[2] = start.delay_s / dt_s;
  lm.minimize(x);

  Fit out;
  out.params = residuals.decode(x);
  // Covariance sqrt(diag((J^T J)^-1) * s^2), s^2 the residual variance with
  // the fitted parameters (and the offset) taken off the degrees of freedom.
  // Only whitened residuals are independent, as this formula assumes: from
  // plain position residuals it is several times too optimistic.
  Eigen::VectorXd r(residuals.values());
  residuals(x, r);
  Eigen::MatrixXd jacobian(residuals.values(), x.size());
  functor.df(x, jacobian);
  const double dof = static_cast<double>(r.size() - x.size() - (noise ? 0 : 1));
  const double variance = dof > 0 ? r.squaredNorm() / dof : kNaN;
  const Eigen::MatrixXd information = jacobian.transpose() * jacobian;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(information);
  out.std = Eigen::VectorXd::Constant(x.size(), kNaN);
  if (lu.isInvertible()) {
    const Eigen::VectorXd diagonal = lu.inverse().diagonal() * variance;
    out.std = diagonal.cwiseMax(0.0).cwiseSqrt();
    // Back from log(sigma) and samples: d sigma = sigma * d log(sigma).
    out.std[1] *= out.params.motor.sigma_per_s;
    if (fit_delay) out.std[2] *= dt_s;
  }
  return out;
}

// The lag-0 and lag-1 autocovariances of the increment residuals are
// walk + 2*white and -white (see NoiseModel).
NoiseModel estimate_noise(const WheelSeries& s, const Parameters& p) {
  const OpenLoopResponse model = simulate_response(p.motor, p.delay_s, s.t_s, s.voltage_v);
  const std::size_t n = s.t_s.size();
  std::vector<double> u(n - 1);
  for (std::size_t i = 1; i < n; ++i) {
    u[i - 1] = (s.position_rad[i] - s.position_rad[i - 1]) -
               (model.position_rad[i] - model.position_rad[i - 1]);
  }
  double lag0 = 0.0;
  double lag1 = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    lag0 += u[i] * u[i];
    if (i > 0) lag1 += u[i] * u[i - 1];
  }
  lag0 /= static_cast<double>(u.size());
  lag1 /= static_cast<double>(u.size() - 1);
  NoiseModel noise;
  // Clamped into the admissible range: white >= 0, and a walk of at least
  // 1e-3 of the total keeps the covariance safely positive definite.
  noise.white_rad2 = std::clamp(-lag1, 0.0, 0.4995 * lag0);
  noise.walk_rad2 = std::max(lag0 - 2.0 * noise.white_rad2, 1e-3 * lag0);
  if (!(lag0 > 0.0)) noise = NoiseModel{1.0, 0.0};  // a perfect fit: any weighting will do
  return noise;
}

}  // namespace ddsbot::sysid
