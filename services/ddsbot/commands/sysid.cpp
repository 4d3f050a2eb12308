#include "commands/sysid.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "commands/recording_input.hpp"
#include "ddsbot_recording_files/recording.hpp"
#include "ddsbot_recording_files/recording_folder.hpp"
#include "ddsbot_identification/identified_yaml.hpp"
#include "ddsbot_identification/identify.hpp"
#include "ddsbot_identification/series.hpp"

namespace ddsbot::launcher {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void print_table(const core::PerWheel<std::optional<sysid::Identification>>& wheels) {
  std::printf("%-6s %-22s %-20s %-14s %-16s %s\n", "wheel", "K [rad/(V*s)]", "sigma [1/s]",
              "delay [ms]", "fit pos/vel [%]", "residual [mrad]");
  for (core::Side side : core::kSides) {
    if (!wheels[side]) continue;
    const sysid::Identification& id = *wheels[side];
    if (std::isnan(id.motor.gain_rad_per_v_s)) {  // no fit was possible at all
      std::printf("%-6s %-22s %-20s %-14s %-16s %s\n", core::name(side), "-", "-", "-", "-",
                  "-   UNUSABLE");
      continue;
    }
    char k[48], sigma[48], delay[48], fit[48];
    std::snprintf(k, sizeof k, "%.4f +- %.4f", id.motor.gain_rad_per_v_s, id.gain_std);
    std::snprintf(sigma, sizeof sigma, "%.3f +- %.3f", id.motor.sigma_per_s, id.sigma_std);
    std::snprintf(delay, sizeof delay, "%.1f +- %.1f", 1e3 * id.delay_s, 1e3 * id.delay_std_s);
    std::snprintf(fit, sizeof fit, "%.2f / %.2f", id.fit_percent, id.velocity_fit_percent);
    std::printf("%-6s %-22s %-20s %-14s %-16s %.2f%s\n", core::name(side), k, sigma, delay, fit,
                1e3 * id.residual_rms_rad, id.usable ? "" : "   UNUSABLE");
  }
  for (core::Side side : core::kSides) {
    if (!wheels[side]) continue;
    for (const std::string& warning : wheels[side]->warnings) {
      std::printf("warning: %s wheel: %s\n", core::name(side), warning.c_str());
    }
  }
}

}  // namespace

CLI::App* add_sysid_command(CLI::App& app, SysidRequest& request) {
  CLI::App* command = app.add_subcommand(
      "sysid", "find the motor constants K and sigma of each wheel from a recorded step response");
  command->footer(
      "The course exercise's step identification (section 3.3) by least squares: fits the first-order motor omega(s)/V(s) = K*sigma/(s+sigma), "
      "and a small input delay, to each wheel's recorded step response, and writes the result "
      "as identified.yaml, whose motors: block you can paste into robot.yaml.\n"
      "Record the experiment first (0 V, about 3 V from 1 s to 3 s, 0 V to 4 s): `ddsbot "
      "launch config/experiments/open_loop_step.yaml --out runs/step` (add --mode hardware for "
      "the real robot), then `ddsbot sysid runs/step/recording.mat`. A MATLAB file saved as the "
      "course does, save('stepData.mat','data') with data = [t, V, omega], works too.\n"
      "The table gives each constant with one standard deviation (+-); fit is MATLAB "
      "compare's NRMSE fit, 100 % being perfect, of the position and of the speed (the speed's "
      "is lower: the encoder quantizes it to 0.196 rad/s per count at 10 ms).");
  command
      ->add_option("file", request.input,
                   "the recording: recording.tsv or recording.mat from ddsbot, a MATLAB "
                   "stepData.mat with an N x 3 `data`, or the serial monitor's three "
                   "tab-separated columns (t, V, omega) saved as .txt")
      ->required();
  command->add_option("-o,--out", request.out,
                      "where to write identified.yaml (default: next to the recording)");
  command
      ->add_option("--voltage-applied", request.voltage_applied,
                   "how the voltage column is meant: until-sample (applied during the tick "
                   "that ends at the row's time: ddsbot's recordings) or from-sample (set at "
                   "the row's time and held to the next: the course's Arduino loop). Default: "
                   "as the file says; a MAT `data` without ddsbot's mark, or three bare "
                   "columns, are from-sample")
      ->check(CLI::IsMember({"until-sample", "from-sample"}));
  command
      ->add_option("--battery-v", request.battery_v,
                   "your battery voltage: a step that reaches it is flagged as saturated")
      ->check(CLI::PositiveNumber);
  command->footer(command->get_footer() + "\n\n" + std::string(
      "Exit status: 0 when every wheel was identified, 1 when a fit is unusable (the "
      "warnings say why; nothing is written), 2 when the file cannot be read."));
  return command;
}

// A folder stands for the recording in it (recording.mat, else recording.tsv).
std::string recording_in(const std::string& input) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(input, ec)) return input;
  for (const char* name : {"recording.mat", "recording.tsv", "recording.mcap"}) {
    if (fs::is_regular_file(fs::path(input) / name, ec)) return (fs::path(input) / name).string();
  }
  throw std::runtime_error(input + ": a folder without recording.mat, recording.tsv or recording.mcap in it");
}

int run_sysid(const SysidRequest& given) {
  const Clock::time_point start = Clock::now();
  SysidRequest request = given;
  recording::Recording recording;
  core::PerWheel<std::optional<sysid::WheelSeries>> series;
  try {
    request.input = recording_in(given.input);
    recording = read_any_recording(request.input);
    if (!request.voltage_applied.empty()) {
      recording.voltage_applied = request.voltage_applied == "from-sample"
                                      ? recording::VoltageApplied::from_sample
                                      : recording::VoltageApplied::until_sample;
      recording.voltage_applied_because = "--voltage-applied";
    }
    for (core::Side side : core::kSides) {
      if (sysid::has_wheel(recording, side)) series[side] = sysid::wheel_series(recording, side);
    }
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  if (!series[core::Side::left] && !series[core::Side::right]) {
    std::fprintf(stderr, "error: %s: no wheel in it (no left_voltage_v or right_voltage_v)\n",
                 request.input.c_str());
    return 2;
  }
  const double read_ms = ms_since(start);

  sysid::IdentifyOptions options;
  options.battery_v = request.battery_v;
  core::PerWheel<std::optional<sysid::Identification>> wheels;
  bool usable = true;
  const Clock::time_point fit_start = Clock::now();
  for (core::Side side : core::kSides) {
    if (!series[side]) continue;
    wheels[side] = sysid::identify(*series[side], options);
    usable = usable && wheels[side]->usable;
  }
  const double fit_ms = ms_since(fit_start);

  std::printf("ddsbot sysid: %s, %zu samples\n", request.input.c_str(), recording.rows());
  std::printf("voltage: applied %s; %s\n",
              recording.voltage_applied == recording::VoltageApplied::until_sample
                  ? "during the tick that ends at each row's time"
                  : "from each row's time to the next",
              recording.voltage_applied_because.c_str());
  print_table(wheels);
  if (usable) {
    const std::filesystem::path input(request.input);
    const std::string out =
        request.out.empty() ? (input.parent_path() / "identified.yaml").string() : request.out;
    try {
      recording::write_whole_file(out, sysid::identified_yaml(input.filename().string(), wheels));
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 2;
    }
    std::printf("wrote %s: paste its motors: block into robot.yaml\n", out.c_str());
  } else {
    std::printf("not written: a fit is unusable (see the warnings)\n");
  }
  std::printf("took %.1f ms (reading %.1f ms, fitting %.1f ms)\n", ms_since(start), read_ms,
              fit_ms);
  return usable ? 0 : 1;
}

}  // namespace ddsbot::launcher
