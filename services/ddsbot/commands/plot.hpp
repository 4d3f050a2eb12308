// `ddsbot plot DIR`: the figures of a recorded run (course §3.3-3.5, 4.2) into
// DIR, with the models laid over the measurement: the open-loop step against
// the model identified from it, the closed-loop step against the prediction
// of the run's own controller on its robot model.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace ddsbot::launcher {

struct PlotRequest {
  std::string dir;
  std::string model;  // identified.yaml or a robot file for the closed-loop prediction
  bool svg = true;
  bool animation = true;
  std::string compare;  // another recording of the same run: its odometry beside this one's
};

CLI::App* add_plot_command(CLI::App& app, PlotRequest& request);

// 0: every figure the recording supports written; 2: nothing to read.
int run_plot(const PlotRequest& request);

}  // namespace ddsbot::launcher
