#include "commands/sweep_table.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "ddsbot_figures/gnuplot.hpp"
#include "ddsbot_figures/sweep_figure.hpp"

namespace ddsbot::launcher {

namespace {

using core::Side;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The step metrics the table has, with their units as the columns name them.
struct Column {
  const char* name;   // after "<wheel>_"
  const char* title;  // the figure's panel
  double sysid::StepMetrics::*field;
  double scale;
};
constexpr Column kColumns[] = {
    {"rise_time_ms", "rise time 10-90 % [ms]", &sysid::StepMetrics::rise_time_s, 1e3},
    {"settling_time_ms", "settling time 5 % [ms]", &sysid::StepMetrics::settling_time_s, 1e3},
    {"overshoot_percent", "overshoot [%]", &sysid::StepMetrics::overshoot_percent, 1.0},
    {"steady_state_error_rad_s", "steady-state error [rad/s]",
     &sysid::StepMetrics::steady_state_error_rad_s, 1.0},
    {"peak_voltage_v", "peak voltage [V]", &sysid::StepMetrics::peak_voltage_v, 1.0},
    {"command_noise_rms_v", "command noise rms [V]", &sysid::StepMetrics::command_noise_rms_v, 1.0},
};

double metric(const std::optional<RunMetrics>& m, Side side, const Column& column) {
  if (!m || !m->wheels[side].found) return kNaN;
  return m->wheels[side].*column.field * column.scale;
}

std::string status(const SweepRunResult& r) {
  if (r.exit_code < 0) return "not-run";
  if (r.stopped && r.exit_code != 0) return "stopped";
  if (r.exit_code != 0) return "failed";
  return r.metrics ? "ok" : "no-metrics";
}

nlohmann::json json_number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json metrics_json(const RunMetrics& m, bool pose) {
  nlohmann::json out;
  for (Side side : core::kSides) {
    const sysid::StepMetrics& w = m.wheels[side];
    out[core::name(side)] = {
        {"found", w.found},
        {"setpoint_rad_s", json_number(w.setpoint_rad_s)},
        {"final_rad_s", json_number(w.final_rad_s)},
        {"steady_state_error_rad_s", json_number(w.steady_state_error_rad_s)},
        {"rise_time_s", json_number(w.rise_time_s)},
        {"settling_time_s", json_number(w.settling_time_s)},
        {"overshoot_percent", json_number(w.overshoot_percent)},
        {"peak_voltage_v", json_number(w.peak_voltage_v)},
        {"saturates", w.saturates},
        {"command_noise_rms_v", json_number(w.command_noise_rms_v)},
        {"speed_noise_rms_rad_s", json_number(w.speed_noise_rms_rad_s)},
    };
  }
  if (pose) {
    out["pose_error_m"] = json_number(m.pose_error_m);
    out["heading_error_rad"] = json_number(m.heading_error_rad);
  }
  return out;
}

}  // namespace

double sweep_throughput(const SweepTotals& totals) {
  return totals.wall_s > 0.0 ? totals.simulated_s / totals.wall_s : 0.0;
}

double prediction_throughput(const SweepTotals& totals) {
  return totals.prediction_wall_s > 0.0 ? totals.predicted_s / totals.prediction_wall_s : 0.0;
}

void write_sweep_tsv(const std::string& path, const SweepPlan& plan,
                     const std::vector<SweepRunResult>& results) {
  const std::string temporary = path + ".tmp";
  std::ofstream out(temporary);
  out << "run";
  for (const SweepAxis& axis : plan.axes) out << '\t' << axis.key;
  out << "\tseed\tstatus\texit_code";
  for (Side side : core::kSides) {
    for (const Column& column : kColumns) out << '\t' << core::name(side) << '_' << column.name;
  }
  out << "\tpose_error_m\theading_error_rad\twall_s\n";
  for (const SweepRunResult& r : results) {
    out << r.point.index + 1;
    for (std::size_t a = 0; a < plan.axes.size(); ++a) {
      out << '\t' << value_text(r.point.values[a], plan.axes[a].integral);
    }
    out << '\t' << r.point.seed << '\t' << status(r) << '\t' << r.exit_code;
    for (Side side : core::kSides) {
      for (const Column& column : kColumns) out << '\t' << plot::number(metric(r.metrics, side, column));
    }
    out << '\t' << plot::number(r.metrics ? r.metrics->pose_error_m : kNaN) << '\t'
        << plot::number(r.metrics ? r.metrics->heading_error_rad : kNaN) << '\t' << plot::number(r.wall_s) << '\n';
  }
  out.close();
  if (!out) throw std::runtime_error("cannot write " + temporary);
  std::filesystem::rename(temporary, path);
}

nlohmann::json sweep_json(const std::string& config, const SweepPlan& plan,
                          const std::vector<SweepRunResult>& results, const SweepTotals& totals) {
  nlohmann::json out;
  out["config"] = config;
  out["seeds"] = plan.seeds;
  out["keys"] = nlohmann::json::array();
  for (const SweepAxis& axis : plan.axes) out["keys"].push_back({{"key", axis.key}, {"values", axis.values}});
  out["runs"] = nlohmann::json::array();
  for (const SweepRunResult& r : results) {
    nlohmann::json run;
    run["run"] = r.point.index + 1;
    run["values"] = nlohmann::json::object();
    for (std::size_t a = 0; a < plan.axes.size(); ++a) run["values"][plan.axes[a].key] = r.point.values[a];
    run["seed"] = r.point.seed;
    run["duration_s"] = r.duration_s;
    run["status"] = status(r);
    run["exit_code"] = r.exit_code;
    run["wall_s"] = r.wall_s;
    if (!r.problem.empty()) run["problem"] = r.problem;
    if (r.metrics) run["metrics"] = metrics_json(*r.metrics, true);
    if (r.predicted) run["predicted"] = metrics_json(*r.predicted, false);
    out["runs"].push_back(run);
  }
  out["jobs"] = totals.jobs;
  out["cores"] = totals.cores;
  out["succeeded"] = totals.succeeded;
  out["wall_s"] = totals.wall_s;
  out["simulated_s"] = totals.simulated_s;
  out["throughput_sim_s_per_s"] = sweep_throughput(totals);
  const double bound = prediction_throughput(totals);
  out["prediction_throughput_sim_s_per_s_per_core"] = bound;
  const double cores_used = static_cast<double>(std::min(totals.jobs, totals.cores));
  out["share_of_prediction_bound"] =
      bound > 0.0 ? sweep_throughput(totals) / (bound * cores_used) : 0.0;
  return out;
}

std::vector<std::string> write_sweep_figures(const std::string& dir, const SweepPlan& plan,
                                             const std::vector<SweepRunResult>& results) {
  std::vector<std::string> files;
  plot::Options options;
  options.svg = false;
  for (std::size_t a = 0; a < plan.axes.size(); ++a) {
    std::vector<double> x;
    std::vector<plot::SweepMetric> metrics;
    for (const Column& column : kColumns) metrics.push_back({column.title, {}, {}});
    metrics.push_back({"pose error [mm]", {}, {}});
    for (const SweepRunResult& r : results) {
      x.push_back(r.point.values[a]);
      for (std::size_t c = 0; c < std::size(kColumns); ++c) {
        metrics[c].left.push_back(metric(r.metrics, Side::left, kColumns[c]));
        metrics[c].right.push_back(metric(r.metrics, Side::right, kColumns[c]));
      }
      // The pose is the robot's, not a wheel's: drawn once, as "left".
      metrics.back().left.push_back(r.metrics ? 1e3 * r.metrics->pose_error_m : kNaN);
      metrics.back().right.push_back(kNaN);
    }
    std::string name = "sweep_" + plan.axes[a].key;
    for (char& c : name) {
      if (c == '[' || c == ']' || c == '/') c = '_';
    }
    for (const std::string& file : plot::sweep_figure(plan.axes[a].key, x, metrics, dir, name, options)) {
      files.push_back(file);
    }
  }
  return files;
}

}  // namespace ddsbot::launcher
