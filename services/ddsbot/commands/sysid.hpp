// `ddsbot sysid FILE`: K and sigma of each wheel from a recorded step
// response (course §3.3), and identified.yaml for robot.yaml.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace ddsbot::launcher {

struct SysidRequest {
  std::string input;
  std::string out;  // empty: identified.yaml next to the input
  double battery_v = 0.0;
  std::string voltage_applied;  // "from-sample" | "until-sample"; empty: as the file says
};

CLI::App* add_sysid_command(CLI::App& app, SysidRequest& request);

// 0: every wheel identified; 1: a fit is unusable (nothing written);
// 2: the input cannot be read.
int run_sysid(const SysidRequest& request);

}  // namespace ddsbot::launcher
