#include "commands/plot.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <iostream>
#include <optional>

#include "ddsbot_config/config_loader.hpp"
#include "ddsbot_node/lifecycle.hpp"
#include "ddsbot_figures/plot.hpp"
#include "ddsbot_recording_files/columns.hpp"
#include "ddsbot_identification/identify.hpp"
#include "ddsbot_identification/open_loop.hpp"
#include "ddsbot_identification/predict.hpp"
#include "commands/model_file.hpp"
#include "commands/recording_input.hpp"

namespace ddsbot::launcher {

namespace fs = std::filesystem;
namespace column = recording::column;
using core::Side;

namespace {

constexpr double kNaN = __builtin_nan("");

std::string recording_file(const fs::path& dir) {
  for (const char* name : {"recording.tsv", "recording.mat", "recording.mcap"}) {
    if (fs::exists(dir / name)) return (dir / name).string();
  }
  throw std::runtime_error("no recording.tsv or recording.mat in " + dir.string() +
                              " (record one with: ddsbot launch CONFIG --out " + dir.string() +
                              ")");
}

// --compare: the other recording's odometry at each row's seq (NaN where it
// has none), as the compared_odom_* columns the path figure draws.
void add_compared_odometry(recording::Recording& recording, const std::string& other_path) {
  std::error_code ec;
  const std::string file =
      fs::is_directory(other_path, ec) ? recording_file(other_path) : other_path;
  const recording::Recording other = read_any_recording(file);
  const std::vector<double>* seq = recording.find(column::kSeq);
  const std::vector<double>* other_seq = other.find(column::kSeq);
  if (seq == nullptr || other_seq == nullptr) {
    throw std::runtime_error("--compare: both recordings need their seq column");
  }
  std::map<double, std::size_t> row_of;
  for (std::size_t i = 0; i < other_seq->size(); ++i) row_of[(*other_seq)[i]] = i;
  const double nan = std::nan("");
  for (const auto& [name, from] : {std::pair{column::kComparedX, column::kOdomX},
                                   std::pair{column::kComparedY, column::kOdomY},
                                   std::pair{column::kComparedPhi, column::kOdomPhi}}) {
    const std::vector<double>* values = other.find(from);
    if (values == nullptr) throw std::runtime_error("--compare: " + file + " has no " + from);
    std::vector<double> column(seq->size(), nan);
    for (std::size_t i = 0; i < seq->size(); ++i) {
      const auto it = row_of.find((*seq)[i]);
      if (it != row_of.end()) column[i] = (*values)[it->second];
    }
    recording.add(name, std::move(column));
  }
}

// The recorder's copy of the effective config: the robot, gains, scenario.
std::optional<config::Config> run_config(const fs::path& dir) {
  const fs::path path = dir / "config.yaml";
  if (!fs::exists(path)) return std::nullopt;
  return config::load_config(path.string());
}

// Open loop: each wheel's model identified from this very recording.
std::string add_open_loop_model(recording::Recording& recording, double battery_v) {
  std::string subtitle;
  for (Side side : core::kSides) {
    if (!sysid::has_wheel(recording, side)) continue;
    const sysid::WheelSeries series = sysid::wheel_series(recording, side);
    sysid::IdentifyOptions options;
    options.battery_v = battery_v;
    const sysid::Identification id = sysid::identify(series, options);
    if (!id.usable) {
      std::fprintf(stderr, "plot: %s wheel: no model to draw (%s)\n", core::name(side),
                   id.warnings.empty() ? "fit unusable" : id.warnings.front().c_str());
      continue;
    }
    // The series skips rows whose state was lost: put the model back on the
    // recording's rows, NaN where the wheel has no sample.
    const std::vector<double> model = sysid::simulate_open_loop(id.motor, id.delay_s, series);
    std::vector<double> column(recording.rows(), kNaN);
    for (std::size_t i = 0; i < model.size() && i < series.rows.size(); ++i) {
      column[series.rows[i]] = model[i];
    }
    recording.add(column::wheel(side, column::kModelVelocity), std::move(column));
    char text[160];
    std::snprintf(text, sizeof text, "%s%s K = %.3f, σ = %.2f (fit %.1f %%)",
                  subtitle.empty() ? "identified: " : ";  ", core::name(side),
                  id.motor.gain_rad_per_v_s, id.motor.sigma_per_s, id.fit_percent);
    subtitle += text;
  }
  return subtitle;
}

// Closed loop: the run's controller on the model, noise off (the expected
// response), tick for tick as the lockstep plant steps it.
std::string add_closed_loop_prediction(recording::Recording& recording,
                                       const config::Config& config,
                                       const std::optional<std::string>& model_file) {
  core::PerWheel<core::MotorParams> motors = config.robot.motors;
  if (model_file) motors = read_motors(*model_file);
  core::SimulationParams simulation = config.plant.simulation;
  simulation.noise.enabled = false;
  simulation.true_motors.reset();
  const auto& t = recording.at(column::kTime);
  const double duration_s = t.empty() ? 0.0 : t.back();
  const sysid::Prediction prediction = sysid::predict_closed_loop(
      config.robot, motors, config.controller, simulation, config.scenario.segments, duration_s);
  for (Side side : core::kSides) {
    const auto& predicted = prediction.wheels[side].true_velocity_rad_s;
    const auto& predicted_t = prediction.wheels[side].t_s;
    // Rows by time: the recording starts at tick 0 in simulated mode, and on
    // hardware at its first sample; match each row to the nearest tick.
    std::vector<double> column(t.size(), kNaN);
    const double period_s = config.robot.sample_period_s;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const auto k = static_cast<std::size_t>(std::llround(t[i] / period_s));
      if (k < predicted.size() && std::fabs(predicted_t[k] - t[i]) < 0.5 * period_s) {
        column[i] = predicted[k];
      }
    }
    recording.add(column::wheel(side, column::kPredictedVelocity), std::move(column));
  }
  char text[160];
  std::snprintf(text, sizeof text, "prediction: Kp = %.3g, Ki = %.3g on K = %.3g, σ = %.3g%s",
                config.controller.kp_v_s_per_rad, config.controller.ki_v_per_rad,
                motors[Side::left].gain_rad_per_v_s, motors[Side::left].sigma_per_s,
                model_file ? " (--model)" : " (the robot model)");
  return text;
}

}  // namespace

CLI::App* add_plot_command(CLI::App& app, PlotRequest& request) {
  CLI::App* command = app.add_subcommand(
      "plot",
      "draw a recorded run's figures into its folder: open_loop.png (step against the "
      "identified model), closed_loop.png (step against setpoint and prediction), "
      "path.png, and the localization animation path.gif and path.html");
  command->add_option("dir", request.dir,
                      "the folder `ddsbot launch --out` recorded into, or a recording.mcap "
                      "(the figures go beside it)")
      ->required();
  command->add_option("--model", request.model,
                      "motors for the closed-loop prediction: identified.yaml or a robot file "
                      "(default: the run's own robot model)");
  command->add_option("--compare", request.compare,
                      "another recording of the same run (a replay with another odometry "
                      "method, say): its odometry drawn beside this one's in path.png, matched "
                      "by seq");
  command->add_flag("!--no-svg", request.svg, "PNG only");
  command->add_flag("!--no-animation", request.animation, "skip path.gif and path.html");
  return command;
}

int run_plot(const PlotRequest& request) {
  const auto started = std::chrono::steady_clock::now();
  std::error_code ec;
  const bool file_given = fs::is_regular_file(request.dir, ec);
  const fs::path dir = file_given ? fs::path(request.dir).parent_path() : fs::path(request.dir);
  recording::Recording recording;
  std::string source;
  try {
    source = file_given ? request.dir : recording_file(dir);
    recording = read_any_recording(source);
    if (!request.compare.empty()) add_compared_odometry(recording, request.compare);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  const std::optional<config::Config> config = run_config(dir);
  if (!config) {
    std::fprintf(stderr, "plot: no config.yaml in %s: no closed-loop prediction\n",
                 dir.string().c_str());
  }

  const plot::Figures which = plot::supported_figures(recording);
  plot::Options options;
  options.svg = request.svg;
  options.progress = &std::cout;
  if (config) {
    options.robot.wheel_base_m = config->robot.wheel_base_m;
    options.robot.wheel_radius_m = config->robot.wheel_radius_m;
  }
  // Each figure's second title line says which model it shows.
  plot::Options open_loop_options = options;
  plot::Options closed_loop_options = options;
  if (which.open_loop) {
    open_loop_options.subtitle =
        add_open_loop_model(recording, config ? config->robot.pwm.battery_v : 0.0);
  }
  if (which.closed_loop && config) {
    const std::optional<std::string> model =
        request.model.empty() ? std::nullopt : std::optional<std::string>(request.model);
    closed_loop_options.subtitle = add_closed_loop_prediction(recording, *config, model);
  }

  std::vector<std::string> files;
  const auto add = [&files](const std::vector<std::string>& more) {
    files.insert(files.end(), more.begin(), more.end());
  };
  if (which.open_loop) add(plot::open_loop(recording, dir.string(), open_loop_options));
  if (which.closed_loop) add(plot::closed_loop(recording, dir.string(), closed_loop_options));
  if (which.path) {
    add(plot::path(recording, dir.string(), options));
    if (request.animation) {
      files.push_back(plot::path_animation_gif(recording, dir.string(), options));
      files.push_back(plot::path_animation_html(recording, dir.string(), options));
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "plot: %s has nothing to draw (no voltage step, setpoint or odometry)\n",
                 source.c_str());
    return kExitConfigError;
  }
  const double took_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("plot: %zu files from %s (%zu samples) in %.2f s:\n", files.size(), source.c_str(),
              recording.rows(), took_s);
  for (const std::string& f : files) std::printf("  %s\n", f.c_str());
  return 0;
}

}  // namespace ddsbot::launcher
