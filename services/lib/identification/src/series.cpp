#include "ddsbot_identification/series.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "ddsbot_recording_files/columns.hpp"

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
  // The voltage as this series means it: applied during the tick ending at t.
  std::vector<double> voltage = *v;
  if (recording.voltage_applied == recording::VoltageApplied::from_sample) {
    for (std::size_t i = voltage.size(); i-- > 1;) voltage[i] = voltage[i - 1];
  }
  struct Column {
    const std::vector<double>* values;
    std::string name;
    double limit;
  };
  std::vector<Column> used{{t, col::kTime, kMaxAbsTime_s},
                           {v, col::wheel(side, col::kVoltage), kMaxAbsVoltage_v}};
  if (p != nullptr) used.push_back({p, col::wheel(side, col::kPosition), kMaxAbsPosition_rad});
  if (w != nullptr) used.push_back({w, col::wheel(side, col::kVelocity), kMaxAbsVelocity_rad_s});
  const std::vector<double>* setpoint = recording.find(col::wheel(side, col::kSetpoint));
  WheelSeries series;
  for (std::size_t i = 0; i < t->size(); ++i) {
    bool complete = true;
    for (const Column& c : used) {
      const double x = (*c.values)[i];
      if (std::isnan(x)) {
        complete = false;
      } else if (!(std::abs(x) <= c.limit)) {
        char text[160];
        std::snprintf(text, sizeof text, "row %zu: %s is %g, beyond any plausible value (|x| <= %g)",
                      i + 1, c.name.c_str(), x, c.limit);
        throw std::runtime_error(text);
      }
    }
    if (!complete) {
      ++series.skipped_rows;
      continue;
    }
    if (setpoint != nullptr && std::isfinite((*setpoint)[i])) ++series.setpoint_rows;
    series.rows.push_back(i);
    series.t_s.push_back((*t)[i]);
    series.voltage_v.push_back(voltage[i]);
    if (p != nullptr) series.position_rad.push_back((*p)[i]);
    if (w != nullptr) series.velocity_rad_s.push_back((*w)[i]);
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
