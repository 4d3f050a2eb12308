// `ddsbot sweep`'s results: sweep.tsv (a row per run: the values, the seed,
// how it ended, each wheel's step metrics, the pose error), sweep.json (the
// same with the in-process prediction's metrics beside the graph's, and the
// throughput), and a figure per swept key.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "commands/sweep_metrics.hpp"
#include "commands/sweep_plan.hpp"

namespace ddsbot::launcher {

struct SweepRunResult {
  SweepPoint point;
  double duration_s = 0.0;  // simulated
  int exit_code = -1;       // -1: never started (the sweep was interrupted first)
  bool stopped = false;     // ended by the sweep's interruption
  double wall_s = 0.0;
  std::optional<RunMetrics> metrics;    // the graph's, from its traces
  std::optional<RunMetrics> predicted;  // predict_closed_loop's, same config
  std::string problem;                  // why there are no metrics: "" when there are
};

struct SweepTotals {
  double simulated_s = 0.0;            // by the runs that ended well
  double wall_s = 0.0;                 // first start to last end
  double predicted_s = 0.0;            // by the in-process prediction, timed
  double prediction_wall_s = 0.0;      // which took this long, on one core
  std::size_t jobs = 1;
  std::size_t cores = 1;
  std::size_t succeeded = 0;
};

// Simulated seconds per wall second: the graph's runs, summed, and the
// in-process prediction's on one core.
double sweep_throughput(const SweepTotals& totals);
double prediction_throughput(const SweepTotals& totals);

// Written as PATH.tmp and renamed. Throws std::runtime_error if it cannot be.
void write_sweep_tsv(const std::string& path, const SweepPlan& plan,
                     const std::vector<SweepRunResult>& results);
nlohmann::json sweep_json(const std::string& config, const SweepPlan& plan,
                          const std::vector<SweepRunResult>& results, const SweepTotals& totals);
// One figure per key, DIR/sweep_<key>.png (and .svg); the files written.
std::vector<std::string> write_sweep_figures(const std::string& dir, const SweepPlan& plan,
                                             const std::vector<SweepRunResult>& results);

}  // namespace ddsbot::launcher
