// Step-response figures of a predicted (or recorded) closed loop.
#include <algorithm>
#include <cmath>
#include <limits>

#include "ddsbot_identification/predict.hpp"

namespace ddsbot::sysid {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSettleBand = 0.05;  // 5 %: a 2 % band lies inside the encoder's limit cycle

// The first time y crosses `level` going from y[from] towards it, linearly
// interpolated between the two samples around the crossing.
double crossing_s(const WheelPrediction& w, std::size_t from, std::size_t to, double level,
                  bool rising) {
  const std::vector<double>& y = w.true_velocity_rad_s;
  for (std::size_t k = from + 1; k < to; ++k) {
    const bool crossed = rising ? y[k] >= level : y[k] <= level;
    if (!crossed) continue;
    const double share = y[k] == y[k - 1] ? 1.0 : (level - y[k - 1]) / (y[k] - y[k - 1]);
    return w.t_s[k - 1] + share * (w.t_s[k] - w.t_s[k - 1]);
  }
  return kNaN;
}

double mean(const std::vector<double>& v, std::size_t from, std::size_t to) {
  double sum = 0.0;
  for (std::size_t k = from; k < to; ++k) sum += v[k];
  return sum / static_cast<double>(to - from);
}

double deviation(const std::vector<double>& v, std::size_t from, std::size_t to) {
  const double centre = mean(v, from, to);
  double squares = 0.0;
  for (std::size_t k = from; k < to; ++k) squares += (v[k] - centre) * (v[k] - centre);
  return std::sqrt(squares / static_cast<double>(to - from));
}

}  // namespace

StepMetrics step_metrics(const WheelPrediction& w, double battery_v) {
  StepMetrics m;
  const std::size_t n = w.t_s.size();
  for (std::size_t k = 0; k < n; ++k) {
    m.peak_voltage_v = std::max(m.peak_voltage_v, std::abs(w.command_v[k]));
  }
  m.saturates = battery_v > 0.0 && m.peak_voltage_v >= battery_v;
  std::size_t step = 1;
  while (step < n && w.setpoint_rad_s[step] == w.setpoint_rad_s[0]) ++step;
  if (step >= n) return m;
  std::size_t end = step;
  while (end < n && w.setpoint_rad_s[end] == w.setpoint_rad_s[step]) ++end;
  m.found = true;
  // The reference of state `step` is the first to differ; the wheel answers
  // from that tick on, so the response is timed from t[step].
  m.step_time_s = w.t_s[step];
  m.setpoint_rad_s = w.setpoint_rad_s[step];

  const double window_s = w.t_s[end - 1] - w.t_s[step];
  const double tail_s = window_s >= 2.0 ? 1.0 : 0.5 * window_s;
  std::size_t tail = step;
  while (tail < end - 1 && w.t_s[tail] < w.t_s[end - 1] - tail_s) ++tail;
  m.final_rad_s = mean(w.true_velocity_rad_s, tail, end);
  m.steady_state_error_rad_s = m.setpoint_rad_s - m.final_rad_s;
  m.command_noise_rms_v = deviation(w.command_v, tail, end);
  m.speed_noise_rms_rad_s = deviation(w.true_velocity_rad_s, tail, end);

  const double start_rad_s = w.true_velocity_rad_s[step];
  const double change = m.final_rad_s - start_rad_s;
  const bool rising = change > 0.0;
  const double t10 = crossing_s(w, step, end, start_rad_s + 0.1 * change, rising);
  const double t90 = crossing_s(w, step, end, start_rad_s + 0.9 * change, rising);
  m.rise_time_s = t90 - t10;

  double extreme = start_rad_s;
  std::size_t last_outside = step;
  for (std::size_t k = step; k < end; ++k) {
    const double y = w.true_velocity_rad_s[k];
    extreme = rising ? std::max(extreme, y) : std::min(extreme, y);
    if (std::abs(y - m.final_rad_s) > kSettleBand * std::abs(change)) last_outside = k;
  }
  m.overshoot_percent = change == 0.0 ? 0.0 : 100.0 * (extreme - m.final_rad_s) / change;
  m.settling_time_s = last_outside + 1 < end ? w.t_s[last_outside + 1] - m.step_time_s : kNaN;
  return m;
}

}  // namespace ddsbot::sysid
