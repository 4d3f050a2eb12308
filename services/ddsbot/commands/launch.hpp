// `ddsbot launch CONFIG`: runs a graph to its end, prints the summary.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "launch/graph_check.hpp"
#include "launch/scheduling.hpp"

namespace ddsbot::launcher {

struct LaunchRequest {
  GraphRequest graph;
  std::string run_id;  // empty: a new one
  Scheduling scheduling;
  bool realtime = false;  // --rt
  int rt_priority = 20;
  std::string summary_json;  // --summary-json FILE; empty: none
};

// The options every command that reads a graph config has: the file, --mode, --domain.
void add_graph_options(CLI::App& command, GraphRequest& request);

CLI::App* add_launch_command(CLI::App& app, LaunchRequest& request);

// The launcher's exit code (docs/running.md#exit-codes: 0, 1, 2, 3, 128+N); throws on a bad
// config or command line (the caller maps it to 2).
int run_launch(LaunchRequest request);

// run.record: removes the oldest recorded runs in `dir` until it holds at
// most `budget_mib`, saying each.
void prune_recordings(const std::string& dir, double budget_mib);

}  // namespace ddsbot::launcher
