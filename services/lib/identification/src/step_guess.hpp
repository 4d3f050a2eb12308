// Where the step is in a record, and first values of K and sigma read off it,
// for the least-squares fit to start from.
#pragma once

#include <cstddef>
#include <optional>

#include "ddsbot_core/motor_model.hpp"
#include "ddsbot_identification/series.hpp"

namespace ddsbot::sysid {

struct StepGuess {
  std::size_t step = 0;     // the first sample whose voltage differs from the first one's
  std::size_t end = 0;      // one past the last sample that still has the step's voltage
  double dt_s = 0.0;        // median sample period
  double duration_s = 0.0;  // while the step's voltage held: t[end-1] - t[step-1]
  core::MotorParams motor;
};

// nullopt when the voltage never changes. Expects t_s increasing, size >= 3.
std::optional<StepGuess> guess_step(const WheelSeries& series);

double median_period_s(const std::vector<double>& t_s);

}  // namespace ddsbot::sysid
