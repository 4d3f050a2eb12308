// What `ddsbot sweep` says about one run: `design`'s step metrics of each
// wheel (sysid::step_metrics, on the true speed), and how far the odometry's
// pose ended from the truth. From a run's lockstep traces, or from the
// in-process prediction of the same config, which in lockstep must agree.
#pragma once

#include <string>

#include <limits>

#include "ddsbot_core/side.hpp"
#include "ddsbot_identification/predict.hpp"

namespace ddsbot::launcher {

struct RunMetrics {
  core::PerWheel<sysid::StepMetrics> wheels;
  // At the last tick the odometry estimated: the distance between its
  // position and the truth, and its heading's error wrapped to (-pi, pi].
  // NaN for a prediction, which has no odometry.
  double pose_error_m = std::numeric_limits<double>::quiet_NaN();
  double heading_error_rad = std::numeric_limits<double>::quiet_NaN();
};

// From TRACE_DIR's plant.csv, controller_left.csv, controller_right.csv and
// odometry.csv, as `ddsbot launch --trace-dir` writes them. A tick the
// controller did not answer counts as a 0 V command with the last reference,
// as the plant applied it. Throws std::runtime_error naming a missing file
// or column.
RunMetrics metrics_from_traces(const std::string& trace_dir, double battery_v);

RunMetrics metrics_from_prediction(const sysid::Prediction& prediction);

}  // namespace ddsbot::launcher
