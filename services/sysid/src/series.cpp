#include "ddsbot_sysid/series.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "ddsbot_recording/columns.hpp"

namespace ddsbot::sysid {

namespace col = recording::column;

bool has_wheel(const recording::Recording& recording, core::Side side) {
  return recording.find(col::wheel(side, col::kVoltage)) != nullptr;
}

WheelSeries wheel_series(const recording::Recording& recording, core::Side side) {
  const std::string wheel = core::name(side);
  const std::vector<double>* t = recording.find(col::kTime);
  const std::vector<double>* v = recording.find(col::wheel(side, col::kVoltage));
  const std::vector<double>* p = recording.find(col::wheel(side, col::kPosition));
  const std::vector<double>* w = recording.find(col::wheel(side, col::kVelocity));
  if (t == nullptr) throw std::runtime_error("the recording has no time column 't_s'");
  if (v == nullptr) {
    throw std::runtime_error("the recording has no " + wheel + " wheel voltage column '" +
                             col::wheel(side, col::kVoltage) + "'");
  }
  if (p == nullptr && w == nullptr) {
    throw std::runtime_error("the recording has neither '" + col::wheel(side, col::kPosition) +
                             "' nor '" + col::wheel(side, col::kVelocity) + "'");
  }
  WheelSeries series;
  for (std::size_t i = 0; i < t->size(); ++i) {
    const bool complete = std::isfinite((*t)[i]) && std::isfinite((*v)[i]) &&
                          (p != nullptr ? std::isfinite((*p)[i]) : std::isfinite((*w)[i]));
    if (!complete) {
      ++series.skipped_rows;
      continue;
    }
    series.rows.push_back(i);
    series.t_s.push_back((*t)[i]);
    series.voltage_v.push_back((*v)[i]);
    if (p != nullptr) series.position_rad.push_back((*p)[i]);
    if (w != nullptr) series.velocity_rad_s.push_back(std::isfinite((*w)[i]) ? (*w)[i] : 0.0);
  }
  const std::size_t n = series.t_s.size();
  if (n == 0) throw std::runtime_error("the " + wheel + " wheel has no complete row");
  if (p == nullptr) {
    // Position from the difference quotient: p_i = p_{i-1} + w_i*(t_i - t_{i-1}).
    series.position_rad.assign(n, 0.0);
    for (std::size_t i = 1; i < n; ++i) {
      series.position_rad[i] = series.position_rad[i - 1] +
                               series.velocity_rad_s[i] * (series.t_s[i] - series.t_s[i - 1]);
    }
  }
  if (w == nullptr) {
    series.velocity_rad_s.assign(n, 0.0);
    for (std::size_t i = 1; i < n; ++i) {
      series.velocity_rad_s[i] = (series.position_rad[i] - series.position_rad[i - 1]) /
                                 (series.t_s[i] - series.t_s[i - 1]);
    }
  }
  return series;
}

}  // namespace ddsbot::sysid
