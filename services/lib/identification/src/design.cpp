#include "ddsbot_identification/design.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ddsbot::sysid {

namespace {

template <typename... Numbers>
std::string line(const char* pattern, Numbers... numbers) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, numbers...);
  return text;
}

// A gain as it is typed: 2.0, 0.48, 10.0.
std::string gain(double value) {
  std::string text = line("%.4g", value);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

}  // namespace

double round_up_two_digits(double value) {
  if (!(value > 0.0) || !std::isfinite(value)) return value;
  const double step = std::pow(10.0, std::floor(std::log10(value)) - 1.0);
  // The 1e-9 keeps a value that is already round (2.0 computed as
  // 2.0000000000000004) from going up a step.
  return std::ceil(value / step - 1e-9) * step;
}

Proposal propose(const core::PerWheel<core::MotorParams>& motors, double sample_period_s,
                 const DesignSpec& spec) {
  const double f = spec.steady_state_fraction;
  if (!(f > 0.0 && f < 1.0)) throw std::invalid_argument("the fraction must be within (0, 1)");
  for (core::Side side : core::kSides) {
    if (!(motors[side].gain_rad_per_v_s > 0.0 && motors[side].sigma_per_s > 0.0)) {
      throw std::invalid_argument(std::string("the ") + core::name(side) +
                                  " motor needs K > 0 and sigma > 0");
    }
  }
  Proposal p;
  // P: K*Kp/(1 + K*Kp) >= f  <=>  K*Kp >= f/(1 - f) (4 for 0.8); the wheel
  // with the smaller K needs the larger gain, and both share it.
  const double loop_gain_needed = f / (1.0 - f);
  const double k_low = std::min(motors[core::Side::left].gain_rad_per_v_s,
                                motors[core::Side::right].gain_rad_per_v_s);
  p.kp_minimum_v_s_per_rad = loop_gain_needed / k_low;
  const double kp_p = round_up_two_digits(p.kp_minimum_v_s_per_rad * (1.0 + spec.margin));
  p.reasoning.push_back(
      line("P steady state K*Kp/(1+K*Kp) >= %.2f needs K*Kp >= %.3f: "
           "Kp >= %.3f/%.4g = %.4f V*s/rad",
           f, loop_gain_needed, loop_gain_needed, k_low, p.kp_minimum_v_s_per_rad));
  p.reasoning.push_back(line("with a %.0f %% margin (battery 7.5-8.2 V moves K by -4..+5 %%) "
                             "%.4f, rounded up to two digits: Kp = ",
                             100.0 * spec.margin, p.kp_minimum_v_s_per_rad * (1.0 + spec.margin)) +
                        gain(kp_p));
  p.reasoning.push_back(
      "no higher: Kp passes the encoder's quantization (0.196 rad/s per count "
      "at 10 ms) and noise straight to the voltage");
  p.kp_v_s_per_rad = kp_p;

  if (spec.pi) {
    // C(s) = Kp + Ki/s = Kp*(s + Ki/Kp)/s. With Ki/Kp = sigma the zero cancels
    // the motor pole and the loop is K*sigma*Kp/s: a first-order closed loop
    // with time constant 1/(K*sigma*Kp) and no steady-state error, and no
    // overshoot (a second pole would bring it).
    double kp = kp_p;
    if (spec.pi_time_constant_s > 0.0) {
      double needed = 0.0;
      for (core::Side side : core::kSides) {
        const core::MotorParams& m = motors[side];
        needed =
            std::max(needed, 1.0 / (m.gain_rad_per_v_s * m.sigma_per_s * spec.pi_time_constant_s));
      }
      kp = round_up_two_digits(needed);
    }
    // Two wheels, one Ki: the slower pole's. The other wheel's zero then
    // sits below its pole: a slow tail, never an overshoot.
    const double sigma_low =
        std::min(motors[core::Side::left].sigma_per_s, motors[core::Side::right].sigma_per_s);
    p.kp_v_s_per_rad = kp;
    p.ki_v_per_rad = round_up_two_digits(kp * sigma_low);
    p.reasoning.push_back(line("PI: Ki = Kp*sigma puts the controller's zero on the motor pole "
                               "(%.4g 1/s): Ki = %.4g*%.4g, rounded up to two digits: Ki = ",
                               sigma_low, kp, sigma_low) +
                          gain(p.ki_v_per_rad) + " V/rad");
    p.reasoning.push_back(
        spec.pi_time_constant_s > 0.0
            ? line("Kp = 1/(K*sigma*tau) for the asked time constant %.3f s",
                   spec.pi_time_constant_s)
            : std::string("Kp as for P: the same noise gain, and now no steady-state error"));
  }

  for (core::Side side : core::kSides) {
    const core::MotorParams& m = motors[side];
    WheelDesign& w = p.wheels[side];
    w.loop_gain = m.gain_rad_per_v_s * p.kp_v_s_per_rad;
    const double a = std::exp(-m.sigma_per_s * sample_period_s);
    // A P loop's figure; the PI loop has a second state (the integral).
    w.contraction = spec.pi ? std::nan("") : a - (1.0 - a) * w.loop_gain;
    if (spec.pi) {
      w.steady_state_fraction = 1.0;
      w.time_constant_s = 1.0 / (w.loop_gain * m.sigma_per_s);
    } else {
      w.steady_state_fraction = w.loop_gain / (1.0 + w.loop_gain);
      w.time_constant_s = 1.0 / (m.sigma_per_s * (1.0 + w.loop_gain));
    }
    if (w.contraction < 0.0) {
      p.warnings.push_back(std::string(core::name(side)) +
                           line(" wheel: the sampled loop alternates (contraction %.2f per "
                                "tick): the gain is high for the %.0f ms sample period",
                                w.contraction, 1e3 * sample_period_s));
    }
    if (w.time_constant_s < 3.0 * sample_period_s) {
      p.warnings.push_back(std::string(core::name(side)) +
                           " wheel: the closed loop is faster than 3 samples; the sampled "
                           "loop will not behave like the continuous design");
    }
  }
  return p;
}

std::vector<std::string> refusals(const Proposal& proposal, const Prediction& quiet, bool pi,
                                  const DesignLimits& limits) {
  std::vector<std::string> out;
  for (core::Side side : core::kSides) {
    const WheelDesign& w = proposal.wheels[side];
    const StepMetrics& m = quiet.wheels[side].metrics;
    const std::string wheel = std::string(core::name(side)) + " wheel: ";
    if (!pi && w.contraction <= -1.0) {
      out.push_back(wheel + line("the sampled loop is unstable: the error is multiplied by "
                                 "%.2f each tick (below -1 it grows, alternating in sign)",
                                 w.contraction));
    }
    if (m.saturates) {
      out.push_back(wheel + line("the 1 rad/s step saturates: the command reaches %.2f V, the "
                                 "battery's voltage, so the loop no longer is the one designed",
                                 m.peak_voltage_v));
    }
    // A PI loop has no closed form here: its predicted step stands for its
    // stability (a P loop's contraction says it exactly).
    if (pi && m.found && std::isnan(m.settling_time_s)) {
      out.push_back(wheel +
                    "the predicted step never settles within 5 % of its final speed (unstable?)");
    }
  }
  if (!(proposal.kp_v_s_per_rad <= limits.kp_max_v_s_per_rad)) {
    out.push_back(line("Kp = %.4g is above controller.kp_v_s_per_rad's range (<= %.4g)",
                       proposal.kp_v_s_per_rad, limits.kp_max_v_s_per_rad));
  }
  if (!(proposal.ki_v_per_rad <= limits.ki_max_v_per_rad)) {
    out.push_back(line("Ki = %.4g is above controller.ki_v_per_rad's range (<= %.4g)",
                       proposal.ki_v_per_rad, limits.ki_max_v_per_rad));
  }
  return out;
}

}  // namespace ddsbot::sysid
