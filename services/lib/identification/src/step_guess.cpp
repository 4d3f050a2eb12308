#include "step_guess.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ddsbot::sysid {

double median_period_s(const std::vector<double>& t_s) {
  std::vector<double> dt;
  for (std::size_t i = 1; i < t_s.size(); ++i) dt.push_back(t_s[i] - t_s[i - 1]);
  if (dt.empty()) return 0.0;
  auto middle = dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2);
  std::nth_element(dt.begin(), middle, dt.end());
  return *middle;
}

std::optional<StepGuess> guess_step(const WheelSeries& s) {
  const std::size_t n = s.t_s.size();
  StepGuess g;
  g.dt_s = median_period_s(s.t_s);
  while (g.step < n && s.voltage_v[g.step] == s.voltage_v[0]) ++g.step;
  if (g.step == n) return std::nullopt;
  g.end = g.step;
  while (g.end < n && s.voltage_v[g.end] == s.voltage_v[g.step]) ++g.end;

  // The step's voltage acts from t[step-1] to t[end-1].
  const std::size_t first = g.step - 1;
  const std::size_t last = g.end - 1;
  const double duration_s = s.t_s[last] - s.t_s[first];
  g.duration_s = duration_s;
  const auto slope = [&](std::size_t a, std::size_t b) {
    return b > a ? (s.position_rad[b] - s.position_rad[a]) / (s.t_s[b] - s.t_s[a]) : 0.0;
  };
  // Speeds from position differences over many samples, not from the
  // difference quotient, which is quantized to one count per tick.
  const double before_rad_s = slope(0, first);
  std::size_t tail = first;
  while (tail < last && s.t_s[tail] < s.t_s[first] + 0.75 * duration_s) ++tail;
  const double after_rad_s = tail < last ? slope(tail, last) : s.velocity_rad_s[last];
  const double change_v = s.voltage_v[g.step] - s.voltage_v[0];
  const double change_rad_s = after_rad_s - before_rad_s;
  g.motor.gain_rad_per_v_s = change_rad_s / change_v;

  // sigma from the lag of the position: after a first-order step the position
  // runs parallel to the ramp of the final speed, 1/sigma behind it (plus any
  // delay). This uses every sample of the step, where the 63 % time of the
  // velocity would be read off one noisy, quantized sample.
  const double travel_rad =
      s.position_rad[last] - s.position_rad[first] - before_rad_s * duration_s;
  const double lag_s = duration_s - travel_rad / change_rad_s;
  const double lowest_s = g.dt_s;
  const double highest_s = std::max(lowest_s, duration_s / 3.0);
  const double tau_s =
      std::isfinite(lag_s) ? std::clamp(lag_s, lowest_s, highest_s) : 2.0 * lowest_s;
  g.motor.sigma_per_s = 1.0 / tau_s;
  return g;
}

}  // namespace ddsbot::sysid
