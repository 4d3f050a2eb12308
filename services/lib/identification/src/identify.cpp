#include "ddsbot_identification/identify.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "ddsbot_identification/open_loop.hpp"
#include "position_fit.hpp"
#include "step_guess.hpp"

namespace ddsbot::sysid {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, a, b, c);
  return text;
}

Identification unusable(Identification id, std::string why) {
  id.motor = {kNaN, kNaN};
  id.gain_std = id.sigma_std = id.delay_s = id.delay_std_s = kNaN;
  id.fit_percent = id.velocity_fit_percent = id.residual_rms_rad = kNaN;
  id.warnings.push_back(std::move(why));
  id.usable = false;
  return id;
}

// The checks that need no fit: what makes one meaningless.
std::optional<std::string> unfit_data(const WheelSeries& s, const IdentifyOptions& options) {
  const std::size_t n = s.t_s.size();
  if (n < std::max<std::size_t>(options.min_samples, 3)) {
    return format("too short: %.0f samples, at least %.0f are needed", static_cast<double>(n),
                  static_cast<double>(options.min_samples));
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (!(s.t_s[i] > s.t_s[i - 1])) {
      return format("time does not increase at sample %.0f (t = %g s)", static_cast<double>(i),
                    s.t_s[i]);
    }
  }
  const auto [low, high] = std::minmax_element(s.position_rad.begin(), s.position_rad.end());
  if (*high - *low < options.min_travel_rad) {
    return format(
        "the wheel never moved: it turned %.4f rad in all (a dead battery, a "
        "disconnected motor or encoder, or a voltage below the friction)",
        *high - *low);
  }
  return std::nullopt;
}

}  // namespace

double nrmse_fit_percent(const std::vector<double>& measured, const std::vector<double>& model) {
  if (measured.empty() || measured.size() != model.size()) return kNaN;
  const double centre = mean(measured);
  double error = 0.0;
  double spread = 0.0;
  for (std::size_t i = 0; i < measured.size(); ++i) {
    error += (measured[i] - model[i]) * (measured[i] - model[i]);
    spread += (measured[i] - centre) * (measured[i] - centre);
  }
  return 100.0 * (1.0 - std::sqrt(error) / std::sqrt(spread));
}

Identification identify(const WheelSeries& s, const IdentifyOptions& options) {
  const std::size_t n = s.t_s.size();
  if (s.voltage_v.size() != n || s.position_rad.size() != n || s.velocity_rad_s.size() != n) {
    throw std::invalid_argument("identify: the wheel series' columns differ in length");
  }
  Identification id;
  id.samples = n;
  if (const auto why = unfit_data(s, options)) return unusable(id, *why);
  // An open-loop experiment may end on a speed setpoint (the scenario's
  // stop): a closed-loop run follows one throughout.
  if (10 * s.setpoint_rows > n) {
    return unusable(id, format("no open-loop step in this recording: %.0f of its %.0f samples "
                               "follow a speed setpoint (a closed-loop run); identify from an "
                               "open-loop voltage step (config/experiments/open_loop_step.yaml)",
                               static_cast<double>(s.setpoint_rows), static_cast<double>(n)));
  }
  std::size_t changes = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (s.voltage_v[i] != s.voltage_v[i - 1]) ++changes;
  }
  // An open-loop experiment holds each voltage for many samples (a step: two
  // changes); a velocity loop moves it nearly every sample.
  if (changes > std::max<std::size_t>(10, n / 20)) {
    return unusable(id, format("no open-loop step in this recording: the voltage changes on "
                               "%.0f of %.0f samples, as a velocity loop's does; identify from "
                               "an open-loop voltage step (config/experiments/open_loop_step.yaml)",
                               static_cast<double>(changes), static_cast<double>(n)));
  }
  const std::optional<StepGuess> guess = guess_step(s);
  if (!guess) {
    return unusable(id, format("no step: the voltage is %g V throughout; K and sigma show only "
                               "in how the wheel answers a change of voltage",
                               s.voltage_v[0]));
  }
  if (s.skipped_rows > 0) {
    id.warnings.push_back(
        format("%.0f rows had no value (NaN: a lost state) in a column used and were "
               "skipped",
               static_cast<double>(s.skipped_rows)));
  }
  if (guess->dt_s > 0.5) {
    id.warnings.push_back(
        format("the samples are %g apart: is t in milliseconds? It must be "
               "in seconds",
               guess->dt_s));
  }
  if (options.battery_v > 0.0) {
    const double peak_v =
        std::abs(*std::max_element(s.voltage_v.begin(), s.voltage_v.end(),
                                   [](double a, double b) { return std::abs(a) < std::abs(b); }));
    if (peak_v >= options.battery_v * (1.0 - 1e-9)) {
      id.warnings.push_back(
          format("saturated: the voltage reaches the battery's %.2f V; the "
                 "motor may have got less than recorded (use a mid-range "
                 "step, about 3 V)",
                 options.battery_v));
    }
  }

  // First plain least squares on positions, from the guess; then again,
  // weighted by the noise the first fit's residuals show.
  const double dt_s = guess->dt_s;
  const bool fit_delay = options.fit_delay;
  Parameters start{guess->motor, fit_delay ? 0.0 : options.fixed_delay_s};
  const Fit first = fit(s, dt_s, start, fit_delay, std::nullopt);
  const NoiseModel noise = estimate_noise(s, first.params);
  Fit result = fit(s, dt_s, first.params, fit_delay, noise);
  double delay_std_s = fit_delay ? result.std[2] : 0.0;
  const double max_delay_s = options.max_delay_samples * dt_s;
  if (fit_delay && result.params.delay_s < 0.0) {
    // A negative delay (the wheel answering before the voltage) is noise
    // around no delay: refit with none.
    result = fit(s, dt_s, Parameters{result.params.motor, 0.0}, false, noise);
    delay_std_s = 0.0;
  } else if (fit_delay && result.params.delay_s > max_delay_s) {
    result = fit(s, dt_s, Parameters{result.params.motor, max_delay_s}, false, noise);
    delay_std_s = 0.0;
    id.warnings.push_back(
        format("the delay came out above the %.0f samples searched and is "
               "held there: is the voltage column shifted?",
               options.max_delay_samples));
  }

  id.motor = result.params.motor;
  id.delay_s = result.params.delay_s;
  id.gain_std = result.std[0];
  id.sigma_std = result.std[1];
  id.delay_std_s = delay_std_s;

  const OpenLoopResponse model = simulate_response(id.motor, id.delay_s, s.t_s, s.voltage_v);
  double offset_rad = 0.0;
  for (std::size_t i = 0; i < n; ++i) offset_rad += s.position_rad[i] - model.position_rad[i];
  offset_rad /= static_cast<double>(n);
  std::vector<double> fitted(n);
  double squares = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    fitted[i] = model.position_rad[i] + offset_rad;
    squares += (s.position_rad[i] - fitted[i]) * (s.position_rad[i] - fitted[i]);
  }
  id.fit_percent = nrmse_fit_percent(s.position_rad, fitted);
  id.residual_rms_rad = std::sqrt(squares / static_cast<double>(n));
  // The measured speed is a difference quotient, the mean speed over the
  // tick; the model's is compared in the same form, not at the instant.
  std::vector<double> measured_rad_s(s.velocity_rad_s.begin() + 1, s.velocity_rad_s.end());
  std::vector<double> model_rad_s(n - 1);
  for (std::size_t i = 1; i < n; ++i) {
    model_rad_s[i - 1] =
        (model.position_rad[i] - model.position_rad[i - 1]) / (s.t_s[i] - s.t_s[i - 1]);
  }
  id.velocity_fit_percent = nrmse_fit_percent(measured_rad_s, model_rad_s);

  id.usable = true;
  if (!(id.motor.gain_rad_per_v_s > 0.0)) {
    id.usable = false;
    id.warnings.push_back(
        "K is not positive: the wheel turns backwards for a positive voltage; "
        "swap the motor's leads or the encoder's channels (firmware/README.md)");
  }
  const double time_constants = guess->duration_s * id.motor.sigma_per_s;
  if (time_constants < options.min_time_constants) {
    id.usable = false;
    id.warnings.push_back(
        format("too short: the step's voltage held %.2f s, %.1f time "
               "constants; hold it %.0f or more so the wheel reaches its "
               "final speed, which sets K",
               guess->duration_s, time_constants, options.min_time_constants));
  }
  if (id.fit_percent < 90.0) {
    id.warnings.push_back(
        format("poor fit (%.1f %%): the first-order model does not describe "
               "this wheel well (friction, a dead zone, slipping?)",
               id.fit_percent));
  }
  return id;
}

}  // namespace ddsbot::sysid
