#include "commands/teleop.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_node/exit_codes.hpp"
#include "ddsbot_node/run_id.hpp"
#include "ddsbot_node/run_registry.hpp"
#include "launch/child_process.hpp"

namespace ddsbot::launcher {

namespace {
constexpr const char* kTeleopProgram = "ddsbot-teleop";
}

CLI::App* add_teleop_command(CLI::App& app, TeleopRequest& request) {
  CLI::App& command = *app.add_subcommand(
      "teleop",
      "drive a running graph from this terminal, as teleop_twist_keyboard does: w/s forward "
      "speed, a/d turn, space stop, q quit");
  command.add_option("config", request.config_path,
                     "the run's graph config (default: the one the newest run was launched with)");
  command
      .add_option("--run-id", request.run_id,
                  "the run to drive: the id `ddsbot launch` printed first (default: the newest "
                  "run on this machine)")
      ->check([](const std::string& id) { return check_run_id(id); });
  command.add_option("--domain", request.domain_id, "DDS domain id, as given to launch")
      ->check(CLI::Range(0, config::kMaxDomainId));
  command.allow_extras();
  command.footer(
      "It publishes the body command (ddsbot/body/command) 20 times a second, stamped with the "
      "run's newest wheel-state stamp, through the controllers' limiter (controller.limits); "
      "the controllers follow it with controller.setpoint_source any or body. Quitting sends "
      "0; if it dies, the controllers' setpoint timeout stops the wheels. A run you drive by "
      "hand wants plant.clock: realtime. Passed on to ddsbot-teleop: --speed-step M/S, "
      "--turn-step RAD/S, --max-speed M/S, --max-turn RAD/S.");
  return &command;
}

int run_teleop(TeleopRequest request) {
  if (request.run_id.empty()) {
    const std::optional<RunRecord> newest = newest_run();
    if (!newest) {
      std::fprintf(stderr,
                   "error: no run is going on this machine (start one with `ddsbot launch`, "
                   "or give --run-id for a run elsewhere)\n");
      return kExitConfigError;
    }
    request.run_id = newest->run_id;
    if (!request.domain_id) request.domain_id = newest->domain_id;
    if (request.config_path.empty()) request.config_path = newest->config_path;
    std::printf("ddsbot teleop: the newest run, %s (domain %d)\n", request.run_id.c_str(),
                *request.domain_id);
    std::fflush(stdout);
  }
  if (request.config_path.empty()) {
    std::fprintf(stderr, "error: with --run-id, give the run's config too\n");
    return kExitConfigError;
  }
  const std::optional<std::string> program = find_executable(kTeleopProgram);
  if (!program) {
    std::fprintf(stderr, "error: %s not found next to ddsbot or on PATH\n", kTeleopProgram);
    return kExitConfigError;
  }
  std::vector<std::string> args{*program, "--config", request.config_path, "--name", "teleop",
                                "--run-id", request.run_id};
  if (request.domain_id) {
    args.push_back("--domain");
    args.push_back(std::to_string(*request.domain_id));
  }
  args.insert(args.end(), request.passed_on.begin(), request.passed_on.end());
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  execv(program->c_str(), argv.data());
  std::fprintf(stderr, "error: cannot start %s: %s\n", program->c_str(), std::strerror(errno));
  return 127;
}

}  // namespace ddsbot::launcher
