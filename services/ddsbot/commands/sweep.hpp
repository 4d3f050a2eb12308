// `ddsbot sweep`: many isolated lockstep runs of one config with keys set to
// a range of values (and noise seeds), several at a time, into one table of
// `design`'s step metrics and the pose error, with a figure per key.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ddsbot::launcher {

struct SweepRequest {
  std::string config;
  std::vector<std::string> sets;  // KEY=A:STEP:B or KEY=V1,V2,...
  int seeds = 1;
  int jobs = 0;  // 0: one per core
  std::optional<double> duration_s;
  std::optional<int> domain_id;
  std::string out_dir;
  bool keep = false;   // each run's traces and recording.mcap stay
  bool force = false;  // more than kMaxSweepRuns runs
  bool figures = true;
};

CLI::App* add_sweep_command(CLI::App& app, SweepRequest& request);

// 0: every run ended well; 1: some failed (the table says which); 2: the
// sweep or a run's config is wrong, and nothing ran.
int run_sweep(const SweepRequest& request);

}  // namespace ddsbot::launcher
