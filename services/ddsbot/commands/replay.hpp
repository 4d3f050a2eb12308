// `ddsbot replay FILE.mcap [--services NAMES] [--topics T,...] [--rate X | --lockstep]`:
// the recorded run's config with its clock replaced by ddsbot-replay, which
// publishes the recording's wheel states and commands again, and only the
// services named (odometry by default) to run on them: odometry, a
// controller or the recorder itself again, without the robot.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "commands/launch.hpp"

namespace ddsbot::launcher {

struct ReplayRequest {
  std::string input;
  std::vector<std::string> services{"odometry"};
  std::vector<std::string> topics;  // empty: ddsbot-replay's default
  double rate = 1.0;
  bool lockstep = false;  // one tick at a time, each once the services answered it
  std::string odometry_method;  // "": the recorded run's

  LaunchRequest launch;  // --domain, --trace-dir, --out, --summary-json, --run-id
};

CLI::App* add_replay_command(CLI::App& app, ReplayRequest& request);
int run_replay(ReplayRequest request);

}  // namespace ddsbot::launcher
