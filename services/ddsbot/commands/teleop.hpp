// `ddsbot teleop [CONFIG] [--run-id ID]`: drive a running graph from this
// terminal (ddsbot-teleop, in its place: the terminal is its). Without an
// id, the newest run on this machine (and its config and domain).
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ddsbot::launcher {

struct TeleopRequest {
  std::string config_path;  // "": the run's own
  std::string run_id;       // "": the newest run on this machine
  std::optional<int> domain_id;
  std::vector<std::string> passed_on;  // --speed-step and the like, for ddsbot-teleop
};

CLI::App* add_teleop_command(CLI::App& app, TeleopRequest& request);
// Replaces this process with ddsbot-teleop; returns only if it cannot.
int run_teleop(TeleopRequest request);

}  // namespace ddsbot::launcher
