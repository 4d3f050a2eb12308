// `ddsbot design`: a velocity-loop gain from the motor constants (course §3.4),
// and what it will do on the robot, predicted by simulating the sampled loop.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace ddsbot::launcher {

struct DesignRequest {
  std::string model;  // identified.yaml, robot.yaml or a graph config
  std::optional<double> gain_rad_per_v_s;
  std::optional<double> sigma_per_s;
  bool pi = false;
  double fraction = 0.8;
  double pi_time_constant_s = 0.0;
  std::string config;          // the robot and the simulation; empty: config/sim.yaml
  std::string prediction_out;  // write the noisy prediction here (.tsv or .mat)
};

CLI::App* add_design_command(CLI::App& app, DesignRequest& request);

// 0: proposed; 1: refused (unstable, saturating or out of range: the reason
// and the largest fraction that works are said); 2: the model or the config
// cannot be read.
int run_design(const DesignRequest& request);

}  // namespace ddsbot::launcher
