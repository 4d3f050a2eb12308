#include "ddsbot_identification/identified_yaml.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace ddsbot::sysid {

namespace {

std::string printf_text(const char* pattern, double a, double b = 0, double c = 0, double d = 0) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, a, b, c, d);
  return text;
}

}  // namespace

std::string identified_yaml(const std::string& source_file,
                            const core::PerWheel<std::optional<Identification>>& wheels) {
  const auto& any = wheels[core::Side::left] ? wheels[core::Side::left] : wheels[core::Side::right];
  if (!any) throw std::invalid_argument("identified_yaml: no wheel was identified");
  double worst_fit = 100.0;
  double worst_velocity_fit = 100.0;
  std::size_t samples = 0;
  for (core::Side side : core::kSides) {
    if (!wheels[side]) continue;
    worst_fit = std::min(worst_fit, wheels[side]->fit_percent);
    worst_velocity_fit = std::min(worst_velocity_fit, wheels[side]->velocity_fit_percent);
    samples = std::max(samples, wheels[side]->samples);
  }
  std::string out = "# identified by ddsbot sysid from " + source_file + " on " +
                    std::to_string(samples) + " samples; fit " +
                    printf_text("%.1f %% / %.1f %%", worst_fit, worst_velocity_fit) + "\n";
  out += "# (NRMSE fit of position / velocity, the worse wheel; +- one standard deviation)\n";
  out += "motors:\n";
  for (core::Side side : core::kSides) {
    const Identification& id = wheels[side] ? *wheels[side] : *any;
    // Five significant digits: the standard deviation is 1e-3 of K at best.
    out += std::string("  ") + core::name(side) + ": " +
           printf_text("{ gain_rad_per_v_s: %.5g, sigma_per_s: %.5g }", id.motor.gain_rad_per_v_s,
                       id.motor.sigma_per_s);
    if (wheels[side]) {
      out += printf_text("   # +- %.2g, %.2g; delay %.1f ms", id.gain_std, id.sigma_std,
                         1e3 * id.delay_s);
    } else {
      out += std::string("   # not in the recording: the ") +
             core::name(side == core::Side::left ? core::Side::right : core::Side::left) +
             " wheel's values";
    }
    out += "\n";
  }
  return out;
}

}  // namespace ddsbot::sysid
