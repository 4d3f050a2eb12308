#include "commands/design.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "ddsbot_config/config_loader.hpp"
#include "ddsbot_config/tables.hpp"
#include "ddsbot_recording_files/recording.hpp"
#include "ddsbot_identification/design.hpp"
#include "ddsbot_identification/predict.hpp"
#include "commands/model_file.hpp"
#include "commands/shipped_config.hpp"

namespace ddsbot::launcher {

namespace {

// The shipped sim.yaml (shipped_config_dir).
std::string default_config() { return (shipped_config_dir() / "sim.yaml").string(); }

// A gain as YAML and a student write it: 2.0, 0.48, 10.0 (never 2 or 2.000000).
std::string gain_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  std::string out = text;
  if (out.find_first_of(".e") == std::string::npos) out += ".0";
  return out;
}

std::string metric(double value, double scale, const char* format) {
  if (std::isnan(value)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, format, value * scale);
  return text;
}

void print_metrics(const sysid::Prediction& quiet, const sysid::Prediction& noisy) {
  std::printf("%-28s %11s %11s %11s %11s\n", "", "left", "", "right", "");
  std::printf("%-28s %11s %11s %11s %11s\n", "", "no noise", "noise", "no noise",
              "noise");
  struct Row {
    const char* name;
    double sysid::StepMetrics::*field;
    double scale;
    const char* format;
  };
  const Row rows[] = {
      {"final speed [rad/s]", &sysid::StepMetrics::final_rad_s, 1.0, "%.4f"},
      {"steady-state error [rad/s]", &sysid::StepMetrics::steady_state_error_rad_s, 1.0, "%.4f"},
      {"rise time 10-90 % [ms]", &sysid::StepMetrics::rise_time_s, 1e3, "%.1f"},
      {"settling time 5 % [ms]", &sysid::StepMetrics::settling_time_s, 1e3, "%.0f"},
      {"speed spread rms [rad/s]", &sysid::StepMetrics::speed_noise_rms_rad_s, 1.0, "%.4f"},
      {"overshoot [%]", &sysid::StepMetrics::overshoot_percent, 1.0, "%.1f"},
      {"peak voltage [V]", &sysid::StepMetrics::peak_voltage_v, 1.0, "%.3f"},
      {"command noise rms [V]", &sysid::StepMetrics::command_noise_rms_v, 1.0, "%.3f"},
  };
  for (const Row& row : rows) {
    std::printf("%-28s", row.name);
    for (core::Side side : core::kSides) {
      for (const sysid::Prediction* p : {&quiet, &noisy}) {
        std::printf(" %11s",
                    metric(p->wheels[side].metrics.*row.field, row.scale, row.format).c_str());
      }
    }
    std::printf("\n");
  }
  std::printf("%-28s", "saturates");
  for (core::Side side : core::kSides) {
    for (const sysid::Prediction* p : {&quiet, &noisy}) {
      std::printf(" %11s", p->wheels[side].metrics.saturates ? "YES" : "no");
    }
  }
  std::printf("\n");
}

}  // namespace

CLI::App* add_design_command(CLI::App& app, DesignRequest& request) {
  CLI::App* command = app.add_subcommand(
      "design", "propose a velocity-loop gain from the motor constants, and predict its step");
  command->footer(
      "The course exercise's velocity-loop design (section 3.4) without the trial and error: proposes the smallest round P gain Kp whose "
      "steady state K*Kp/(1+K*Kp) reaches the fraction of the setpoint you ask (0.8: within "
      "20 %), with a 5 % margin for the battery; with --pi also Ki = Kp*sigma, which cancels the "
      "motor's pole and leaves no steady-state error. Then it simulates the course's closed-loop "
      "step (0 -> 1 rad/s at 1 s, to 4 s) exactly as the graph runs it: 8-bit PWM, encoder "
      "counts, the difference-quotient speed, and once without and once with the course's measurement noise. "
      "It ends with a controller: block to paste into your graph config.");
  CLI::Option* model = command->add_option(
      "--model", request.model,
      "the motor constants: identified.yaml from `ddsbot sysid`, robot.yaml, or the "
      "recording.mcap of an open-loop step (identified first, as sysid does)");
  CLI::Option* gain = command->add_option("--gain", request.gain_rad_per_v_s,
                                          "K of both motors, rad/(V*s) (instead of --model)");
  CLI::Option* sigma = command->add_option("--sigma", request.sigma_per_s,
                                           "sigma of both motors, 1/s (with --gain)");
  gain->check(CLI::PositiveNumber)->needs(sigma)->excludes(model);
  sigma->check(CLI::PositiveNumber)->needs(gain)->excludes(model);
  command->add_flag("--pi", request.pi, "a PI controller instead of P");
  command
      ->add_option("--fraction", request.fraction,
                   "the share of the setpoint a P loop must settle at (default 0.8)")
      ->check(CLI::Range(0.01, 0.99));
  command
      ->add_option("--pi-time-constant", request.pi_time_constant_s,
                   "with --pi: the closed loop's time constant in s (default: the one that "
                   "keeps the P gain, so no more noise on the voltage)")
      ->check(CLI::PositiveNumber);
  command->add_option("--config", request.config,
                      "graph config for the other robot constants (wheels, encoder, battery, "
                      "sample period) and the simulation (noise, delay); default config/sim.yaml");
  command->add_option("--prediction-out", request.prediction_out,
                      "write the predicted run with noise as a recording (.tsv or .mat), for "
                      "ddsbot plot or MATLAB");
  command->footer(command->get_footer() + "\n\n" + std::string("Example: ddsbot design --model runs/step/identified.yaml --pi"));
  return command;
}

int run_design(const DesignRequest& request) {
  if (request.model.empty() && !request.gain_rad_per_v_s) {
    std::fprintf(stderr, "error: give --model FILE, or --gain K and --sigma S\n");
    return 2;
  }
  const std::string config_path = request.config.empty() ? default_config() : request.config;
  config::Config config;
  core::PerWheel<core::MotorParams> motors;
  try {
    config = config::load_config(config_path);
    if (request.model.empty()) {
      for (core::Side side : core::kSides) {
        motors[side] = {*request.gain_rad_per_v_s, *request.sigma_per_s};
      }
    } else {
      motors = read_motors(request.model);
    }
  } catch (const std::runtime_error& e) {  // ConfigErrors is one
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }

  std::printf(
      "ddsbot design: left K = %.5g rad/(V*s), sigma = %.5g 1/s; right K = %.5g, "
      "sigma = %.5g\n",
      motors[core::Side::left].gain_rad_per_v_s, motors[core::Side::left].sigma_per_s,
      motors[core::Side::right].gain_rad_per_v_s, motors[core::Side::right].sigma_per_s);
  std::printf("robot and simulation from %s\n\n", config_path.c_str());
  sysid::DesignSpec spec;
  spec.steady_state_fraction = request.fraction;
  spec.pi = request.pi;
  spec.pi_time_constant_s = request.pi_time_constant_s;
  // The gains' declared ranges: a proposal `check` would refuse is no proposal.
  const sysid::DesignLimits limits{
      *config::controller_table().doc("kp_v_s_per_rad").bounds->high,
      *config::controller_table().doc("ki_v_per_rad").bounds->high};

  // The controllers are configured with the model; the plant moves it too.
  core::RobotParams robot = config.robot;
  robot.motors = motors;
  core::SimulationParams quiet = config.plant.simulation;
  quiet.noise.enabled = false;
  core::SimulationParams noisy = config.plant.simulation;
  noisy.noise.enabled = true;
  const auto segments = sysid::seed_step_segments();
  const auto predict = [&](const sysid::Proposal& p, const core::SimulationParams& simulation) {
    core::ControllerSettings settings = config.controller;
    settings.kp_v_s_per_rad = p.kp_v_s_per_rad;
    settings.ki_v_per_rad = p.ki_v_per_rad;
    return sysid::predict_closed_loop(robot, motors, settings, simulation, segments,
                                      sysid::kCourseStepDuration_s);
  };
  // Why the proposal for `fraction` cannot be used (empty: it can).
  const auto refused = [&](double fraction) {
    sysid::DesignSpec asked = spec;
    asked.steady_state_fraction = fraction;
    const sysid::Proposal p = sysid::propose(motors, config.robot.sample_period_s, asked);
    return sysid::refusals(p, predict(p, quiet), spec.pi, limits);
  };

  const sysid::Proposal proposal = sysid::propose(motors, config.robot.sample_period_s, spec);
  for (const std::string& line : proposal.reasoning) std::printf("%s\n", line.c_str());
  std::printf("\nproposal: Kp = %s V*s/rad, Ki = %s V/rad\n",
              gain_text(proposal.kp_v_s_per_rad).c_str(), gain_text(proposal.ki_v_per_rad).c_str());
  std::printf("%-6s %8s %14s %10s %22s\n", "wheel", "K*Kp", "steady state", "tau [ms]",
              "contraction per tick");
  for (core::Side side : core::kSides) {
    const sysid::WheelDesign& w = proposal.wheels[side];
    std::printf("%-6s %8.3f %12.1f %% %10.1f %22s\n", core::name(side), w.loop_gain,
                100.0 * w.steady_state_fraction, 1e3 * w.time_constant_s,
                metric(w.contraction, 1.0, "%.3f").c_str());
  }
  for (const std::string& w : proposal.warnings) std::printf("warning: %s\n", w.c_str());

  const auto start = std::chrono::steady_clock::now();
  const sysid::Prediction quiet_run = predict(proposal, quiet);
  const sysid::Prediction noisy_run = predict(proposal, noisy);
  const double predict_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const std::vector<std::string> reasons =
      sysid::refusals(proposal, quiet_run, spec.pi, limits);
  std::printf(
      "\npredicted: the course's closed-loop step, 0 -> 1 rad/s at 1 s, to 4 s, sampled as the graph "
      "runs it (noise power %g at %g s, seed %llu), on the true speed; %.1f ms\n",
      noisy.noise.power, noisy.noise.sample_time_s,
      static_cast<unsigned long long>(noisy.noise.seed), predict_ms);
  print_metrics(quiet_run, noisy_run);
  std::printf(
      "(with noise the speed keeps leaving the 5 %% band, so its settling time is when "
      "it last did; the spread says by how much)\n");
  if (!reasons.empty()) {
    std::printf("\nrefused: this proposal cannot run the robot as designed:\n");
    for (const std::string& reason : reasons) std::printf("  %s\n", reason.c_str());
    // The gain grows with the fraction, and with it every reason above: the
    // largest fraction that works is found by bisection, to 0.001.
    double works = 0.01;
    if (!refused(works).empty()) {
      std::printf(
          "no fraction from %.2f up works with these motors and this battery: K = %.4g "
          "rad/(V*s) needs a gain the loop cannot take (check the model's units)\n",
          works,
          std::min(motors[core::Side::left].gain_rad_per_v_s,
                   motors[core::Side::right].gain_rad_per_v_s));
      return 1;
    }
    double fails = request.fraction;
    while (fails - works > 1e-3) {
      const double middle = 0.5 * (works + fails);
      (refused(middle).empty() ? works : fails) = middle;
    }
    const double largest = std::floor(works * 1000.0) / 1000.0;
    sysid::DesignSpec asked = spec;
    asked.steady_state_fraction = largest;
    const sysid::Proposal best = sysid::propose(motors, config.robot.sample_period_s, asked);
    std::printf("the largest fraction that works: --fraction %.3f (Kp = %s V*s/rad)\n", largest,
                gain_text(best.kp_v_s_per_rad).c_str());
    return 1;
  }
  if (!request.prediction_out.empty()) {
    try {
      const recording::Recording table = sysid::prediction_table(noisy_run);
      if (request.prediction_out.size() > 4 &&
          request.prediction_out.compare(request.prediction_out.size() - 4, 4, ".mat") == 0) {
        recording::write_mat(table, request.prediction_out);
      } else {
        recording::write_tsv(table, request.prediction_out);
      }
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 2;
    }
    std::printf("wrote the prediction with noise to %s\n", request.prediction_out.c_str());
  }
  std::printf(
      "\npaste into your graph config (e.g. config/sim.yaml):\ncontroller:\n"
      "  kp_v_s_per_rad: %s\n  ki_v_per_rad: %s\n",
      gain_text(proposal.kp_v_s_per_rad).c_str(), gain_text(proposal.ki_v_per_rad).c_str());
  return 0;
}

}  // namespace ddsbot::launcher
