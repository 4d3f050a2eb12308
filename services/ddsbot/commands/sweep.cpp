#include "commands/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "commands/sweep_config.hpp"
#include "commands/sweep_metrics.hpp"
#include "commands/sweep_plan.hpp"
#include "commands/sweep_runner.hpp"
#include "commands/sweep_table.hpp"
#include "ddsbot_config/config_loader.hpp"
#include "ddsbot_config/effective_config.hpp"
#include "ddsbot_config/tables.hpp"
#include "ddsbot_dds/shutdown_signal.hpp"
#include "ddsbot_identification/predict.hpp"
#include "launch/child_process.hpp"

namespace ddsbot::launcher {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kListedProblems = 10;
constexpr double kBoundTiming_s = 0.2;  // long enough to time a millisecond computation

// Every key a sweep may name, as the effective config spells it.
std::vector<config::ParamDoc> sweepable_docs() {
  std::vector<config::ParamDoc> docs = config::graph_table().docs();
  for (config::ParamDoc doc : config::robot_file_table().docs("robot.")) docs.push_back(doc);
  return docs;
}

std::string run_name(std::size_t index) {
  char text[16];
  std::snprintf(text, sizeof text, "%04zu", index + 1);
  return text;
}

std::string describe(const SweepPlan& plan, const SweepPoint& point) {
  std::string text;
  for (std::size_t a = 0; a < plan.axes.size(); ++a) {
    text += (a == 0 ? "" : " ") + plan.axes[a].key + "=" +
            value_text(point.values[a], plan.axes[a].integral);
  }
  if (point.seed != 0) text += " seed=" + std::to_string(point.seed);
  return text;
}

std::vector<KeyValue> settings_of(const SweepPlan& plan, const SweepPoint& point) {
  std::vector<KeyValue> values;
  for (std::size_t a = 0; a < plan.axes.size(); ++a) {
    values.push_back({plan.axes[a].key, value_text(point.values[a], plan.axes[a].integral)});
  }
  if (point.seed != 0) {
    values.push_back({kNoiseKey, "true"});
    values.push_back({kSeedKey, std::to_string(point.seed)});
  }
  return values;
}

std::string short_metrics(const RunMetrics& m) {
  const sysid::StepMetrics& left = m.wheels[core::Side::left];
  char text[160];
  if (!left.found) {
    std::snprintf(text, sizeof text, "no setpoint step; pose error %.1f mm", 1e3 * m.pose_error_m);
  } else {
    std::snprintf(text, sizeof text,
                  "left rise %.1f ms, overshoot %.1f %%, error %.4f rad/s, peak %.2f V; pose "
                  "error %.1f mm",
                  1e3 * left.rise_time_s, left.overshoot_percent, left.steady_state_error_rad_s,
                  left.peak_voltage_v, 1e3 * m.pose_error_m);
  }
  return text;
}

sysid::Prediction predict(const config::Config& config, double duration_s) {
  return sysid::predict_closed_loop(
      config.robot, config.plant.simulation.true_motors.value_or(config.robot.motors),
      config.controller, config.plant.simulation, config.scenario.segments, duration_s);
}

}  // namespace

CLI::App* add_sweep_command(CLI::App& app, SweepRequest& request) {
  CLI::App* command = app.add_subcommand(
      "sweep", "run a config over a range of values, in isolated lockstep runs at once, into "
               "one table of step metrics");
  command->add_option("config", request.config, "graph config in lockstep, e.g. config/sim.yaml")
      ->required();
  command
      ->add_option("--set", request.sets,
                   "a key and its values: KEY=A:STEP:B (A to B inclusive) or KEY=V1,V2,...; "
                   "any numeric key of `ddsbot params`, robot constants as robot.KEY, list "
                   "items as scenario.segments[1].velocity_rad_s; repeat for every "
                   "combination")
      ->required();
  command->add_option("--seeds", request.seeds,
                      "each combination this many times with the plant's noise on, seeds "
                      "1..N (default 1: the config's noise and seed as they are)")
      ->check(CLI::Range(1, 1000));
  command->add_option("-j,--jobs", request.jobs,
                      "runs at a time (default: one per core)")
      ->check(CLI::Range(1, 256));
  command->add_option("-d,--duration", request.duration_s,
                      "simulated seconds per run (default: the config's run.duration_s)")
      ->check(CLI::PositiveNumber);
  command->add_option("--domain", request.domain_id, "DDS domain of every run (each has its own partition)")
      ->check(CLI::Range(0, config::kMaxDomainId));
  command->add_option("-o,--out", request.out_dir,
                      "a new or empty folder: sweep.tsv, sweep.json, sweep_KEY.png, and "
                      "runs/NNNN/ with each run's config, log and summary")
      ->required();
  command->add_flag("--keep", request.keep,
                    "keep each run's traces and its recording.mcap (runs/NNNN/rec)");
  command->add_flag("--force", request.force,
                    "run more than " + std::to_string(kMaxSweepRuns) + " combinations");
  command->add_flag("!--no-figures", request.figures, "write no figures (no gnuplot needed)");
  command->footer(
      "Every run is its own `ddsbot launch` in its own DDS partition, so the runs cannot "
      "hear each other, and in lockstep each gives the same traces as it would alone. The "
      "metrics are `ddsbot design`'s, of the first setpoint step, on each wheel's true "
      "speed; the pose error is the odometry's distance from the truth at the end. "
      "sweep.json has, beside each run's, the in-process prediction of the same config, "
      "which in lockstep must agree.\n\nExample: ddsbot sweep config/sim.yaml --set "
      "controller.kp_v_s_per_rad=0.5:0.5:4 --seeds 5 --out runs/kp");
  return command;
}

int run_sweep(const SweepRequest& request) {
  // Everything is checked before anything runs: the keys, the plan, the
  // config and every run's config.
  SweepPlan plan;
  plan.seeds = request.seeds;
  const std::vector<config::ParamDoc> docs = sweepable_docs();
  for (const std::string& text : request.sets) plan.axes.push_back(parse_axis(text, docs));
  check_plan(plan, request.force);
  const config::Config base = config::load_effective_config(request.config, std::nullopt, request.domain_id);
  if (!base.lockstep()) {
    throw SweepError(request.config + ": a sweep runs lockstep simulations (mode: simulated, "
                     "plant.clock: lockstep)");
  }
  const fs::path out(request.out_dir);
  std::error_code error;
  if (fs::exists(out, error) && !(fs::is_directory(out, error) && fs::is_empty(out, error))) {
    throw SweepError(request.out_dir + ": not an empty folder (a sweep writes a new one)");
  }
  const bool made_out = !fs::exists(out, error);
  fs::create_directories(out / "runs");
  const std::vector<SweepPoint> points = expand(plan);
  const std::string effective = config::to_yaml(base);
  std::vector<config::Config> configs;
  std::vector<std::string> problems;
  std::vector<fs::path> refused;
  const auto add_problem = [&](std::string problem) {
    if (problems.size() < kListedProblems) problems.push_back(std::move(problem));
    else if (problems.size() == kListedProblems) problems.push_back("(and more)");
  };
  for (const SweepPoint& point : points) {
    std::string text;
    try {
      text = with_values(effective, settings_of(plan, point));
    } catch (const std::invalid_argument& e) {  // a list item that is not there
      add_problem(describe(plan, point) + ":\n  " + e.what());
      continue;
    }
    const fs::path dir = out / "runs" / run_name(point.index);
    fs::create_directories(dir);
    const std::string path = (dir / "config.yaml").string();
    std::ofstream(path) << "# ddsbot sweep, run " << point.index + 1 << ": "
                        << describe(plan, point) << "\n" << text;
    try {
      configs.push_back(config::load_config(path));
    } catch (const std::exception& e) {
      // Values in their ranges that the config as a whole refuses (a rule
      // between keys): the file stays, so that the message's positions lead
      // to it.
      refused.push_back(dir);
      add_problem(describe(plan, point) + ":\n" + e.what());
    }
  }
  if (!problems.empty()) {
    std::string message = "some runs' configs are refused; nothing was run:";
    if (refused.empty()) {
      fs::remove_all(made_out ? out : out / "runs", error);
    } else {
      for (const SweepPoint& point : points) {
        const fs::path dir = out / "runs" / run_name(point.index);
        if (std::find(refused.begin(), refused.end(), dir) == refused.end()) fs::remove_all(dir, error);
      }
      message = "some runs' configs are refused (kept in " + (out / "runs").string() +
                " to read; remove the folder to sweep into it again); nothing was run:";
    }
    for (const std::string& p : problems) message += "\n" + p;
    throw SweepError(message);
  }

  const std::size_t cores = std::max(1U, std::thread::hardware_concurrency());
  const std::size_t jobs = request.jobs > 0 ? static_cast<std::size_t>(request.jobs) : cores;
  const std::optional<std::string> self = find_executable("ddsbot");
  if (!self) throw std::runtime_error("ddsbot not found next to itself");
  std::vector<Job> work;
  for (const SweepPoint& point : points) {
    const fs::path dir = out / "runs" / run_name(point.index);
    Job job;
    job.args = {"launch", (dir / "config.yaml").string(), "--trace-dir", (dir / "traces").string(),
                "--summary-json", (dir / "summary.json").string()};
    if (request.duration_s) {
      job.args.insert(job.args.end(), {"--duration", value_text(*request.duration_s, false)});
    }
    if (request.keep) job.args.insert(job.args.end(), {"--out", (dir / "rec").string()});
    if (request.domain_id) job.args.insert(job.args.end(), {"--domain", std::to_string(*request.domain_id)});
    job.log_path = (dir / "launch.log").string();
    work.push_back(job);
  }
  std::printf("ddsbot sweep: %zu runs (%zu combinations x %d seed%s), %zu at a time, into %s\n",
              points.size(), points.size() / static_cast<std::size_t>(plan.seeds), plan.seeds,
              plan.seeds == 1 ? "" : "s", jobs, request.out_dir.c_str());
  std::fflush(stdout);

  std::vector<SweepRunResult> results(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    results[i].point = points[i];
    results[i].duration_s = request.duration_s.value_or(configs[i].run.duration_s);
  }
  SweepTotals totals;
  totals.jobs = jobs;
  totals.cores = cores;
  // The bound: the same computation without DDS, in this process, on one
  // core, timed before the runs load the machine.
  const double first_duration_s = request.duration_s.value_or(configs.front().run.duration_s);
  const auto bound_start = Clock::now();
  do {
    predict(configs.front(), first_duration_s);
    totals.predicted_s += first_duration_s;
    totals.prediction_wall_s = std::chrono::duration<double>(Clock::now() - bound_start).count();
  } while (totals.prediction_wall_s < kBoundTiming_s);
  std::size_t finished = 0;
  const auto started = Clock::now();
  // SIGINT and SIGTERM while the runs go: no run starts any more, the
  // running ones stop as a launch does, and the table is written of what ended.
  const dds::ShutdownSignal interrupt;
  const std::size_t not_run = run_jobs(*self, work, jobs, [&](const JobEnd& end) {
    SweepRunResult& r = results[end.index];
    r.exit_code = end.exit_code;
    r.wall_s = end.wall_s;
    r.stopped = interrupt.signal_number() != 0;
    const config::Config& config = configs[end.index];
    const fs::path dir = out / "runs" / run_name(end.index);
    r.predicted = metrics_from_prediction(predict(config, r.duration_s));
    if (r.exit_code == 0) {
      try {
        r.metrics = metrics_from_traces((dir / "traces").string(), config.robot.pwm.battery_v);
        ++totals.succeeded;
        totals.simulated_s += r.duration_s;
      } catch (const std::exception& e) {
        r.problem = e.what();
      }
      if (!request.keep) fs::remove_all(dir / "traces", error);
    } else if (r.stopped) {
      r.problem = "stopped with the sweep";
    } else {
      r.problem = "the run failed (exit " + std::to_string(r.exit_code) + "): see " +
                  (dir / "launch.log").string();
    }
    ++finished;
    std::printf("[%zu/%zu] %s: %s (%.1f s)\n", finished, points.size(),
                describe(plan, r.point).c_str(),
                r.metrics   ? short_metrics(*r.metrics).c_str()
                : r.stopped ? "stopped"
                            : ("FAILED: " + r.problem).c_str(),
                r.wall_s);
    std::fflush(stdout);
  }, [&] { return interrupt.signal_number() != 0; });
  totals.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
  if (interrupt.signal_number() != 0) {
    std::printf("%s: the running runs were stopped, %zu never started; the table holds what "
                "ended\n",
                strsignal(interrupt.signal_number()), not_run);
  }

  write_sweep_tsv((out / "sweep.tsv").string(), plan, results);
  const nlohmann::json summary = sweep_json(request.config, plan, results, totals);
  {
    std::ofstream file(out / "sweep.json.tmp");
    file << summary.dump(2) << "\n";
  }
  fs::rename(out / "sweep.json.tmp", out / "sweep.json");
  std::printf("wrote %s and sweep.json: %zu of %zu runs ok\n", (out / "sweep.tsv").c_str(),
              totals.succeeded, points.size());
  if (request.figures && totals.succeeded > 0) {
    try {
      for (const std::string& file : write_sweep_figures(out.string(), plan, results)) {
        std::printf("wrote %s\n", file.c_str());
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "warning: no figures: %s\n", e.what());
    }
  }
  std::printf(
      "throughput: %.1f simulated s per wall s with %zu job%s on %zu core%s; the in-process "
      "prediction (no DDS) %.0f per core: %.1f %% of its bound\n",
      summary["throughput_sim_s_per_s"].get<double>(), jobs, jobs == 1 ? "" : "s", cores,
      cores == 1 ? "" : "s", summary["prediction_throughput_sim_s_per_s_per_core"].get<double>(),
      100.0 * summary["share_of_prediction_bound"].get<double>());
  if (interrupt.signal_number() != 0) return 128 + interrupt.signal_number();
  return totals.succeeded == points.size() ? 0 : 1;
}

}  // namespace ddsbot::launcher
