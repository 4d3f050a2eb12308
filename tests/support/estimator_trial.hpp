// How well a velocity estimator follows the simulated truth: the plant run
// open loop at a constant voltage, its samples fed to the estimator, the
// RMS of estimate minus true speed over the steady part. Shared by the
// unit test that holds edge timing to its goal and by the benchmark that
// reports the table.
#pragma once

#include "ddsbot_core/diff_drive_plant.hpp"
#include "ddsbot_core/velocity_estimator.hpp"

namespace ddsbot::core {

struct EstimatorTrial {
  double speed_rad_s = 0.0;  // the steady speed the voltage gives
  double rms_error_rad_s = 0.0;
};

// Runs `robot` at the voltage nearest to `target_rad_s` for `seconds`,
// scoring the last three quarters (the motor settles within the first).
// Edge times are floored to `edge_resolution_ns`: micros() on a 16 MHz AVR
// counts in steps of 4 us.
EstimatorTrial run_estimator_trial(const RobotParams& robot, const SimulationParams& simulation,
                                   VelocityEstimatorKind kind, double target_rad_s, double seconds,
                                   std::int64_t edge_resolution_ns = 1);

}  // namespace ddsbot::core
