#include "commands/record.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_node/run_id.hpp"
#include "ddsbot_node/service_roster.hpp"
#include "commands/export.hpp"
#include "launch/child_process.hpp"

namespace ddsbot::launcher {

CLI::App* add_record_command(CLI::App& app, RecordRequest& request) {
  CLI::App& command = *app.add_subcommand(
      "record",
      "record a run that is already going (started by `ddsbot launch`, which prints its run "
      "id) until Ctrl-C; `ddsbot launch --out DIR` records its own run");
  command.add_option("config", request.config_path, "the run's graph config")->required();
  command
      .add_option("--run-id", request.run_id,
                  "the run to record: the id `ddsbot launch` printed first")
      ->required()
      ->check([](const std::string& id) { return check_run_id(id); });
  command.add_option("-o,--out", request.out_dir, "folder for recording.mcap (and the recording.tsv and recording.mat derived from it)")
      ->required();
  command.add_option("--domain", request.domain_id, "DDS domain id, as given to launch")
      ->check(CLI::Range(0, config::kMaxDomainId));
  command.add_flag("--force", request.force,
                   "replace a recording already in the folder (and identified.yaml and the "
                   "figures derived from it); without it such a folder is refused");
  command.add_flag("--lossless", request.lossless,
                   "a wheel state that never reached the recorder fails the recording");
  command
      .add_option("--timeout", request.timeout_s,
                  "seconds to wait for the run (its wheel states and commands) before giving up, "
                  "saying what was missing; 0: wait as long as it takes")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));
  return &command;
}

namespace {
volatile sig_atomic_t g_recorder_pid = 0;
void pass_on(int signal_number) {
  if (g_recorder_pid > 0) kill(static_cast<pid_t>(g_recorder_pid), signal_number);
}
}  // namespace

int run_record(const RecordRequest& request) {
  const std::optional<std::string> program = find_executable(kRecorderProgram);
  if (!program) throw std::runtime_error("ddsbot-recorder not found next to ddsbot or on PATH");
  std::vector<std::string> args{*program,       "--config", request.config_path,
                                "--name",       "recorder", "--run-id",
                                request.run_id, "--out",    request.out_dir};
  if (request.domain_id) {
    args.push_back("--domain");
    args.push_back(std::to_string(*request.domain_id));
  }
  if (request.force) args.push_back("--force");
  if (request.lossless) args.push_back("--lossless");
  args.push_back("--ready-timeout");
  args.push_back(std::to_string(request.timeout_s));
  std::printf(
      "ddsbot record: waiting up to %s for run %s (partition %s) to be found%s\n",
      request.timeout_s > 0.0 ? (std::to_string(static_cast<int>(request.timeout_s)) + " s").c_str()
                              : "forever",
      request.run_id.c_str(), partition_of(request.run_id).c_str(),
      request.domain_id ? (" on domain " + std::to_string(*request.domain_id)).c_str() : "");
  std::fflush(stdout);
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error(std::string("cannot fork: ") + std::strerror(errno));
  if (child == 0) {
    execv(program->c_str(), argv.data());
    std::fprintf(stderr, "cannot start %s: %s\n", program->c_str(), std::strerror(errno));
    _exit(127);
  }
  // Ctrl-C reaches both (one process group); a SIGTERM to this process is
  // passed on, and the recorder closes its file either way.
  g_recorder_pid = child;
  struct sigaction action {};
  action.sa_handler = pass_on;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  g_recorder_pid = 0;
  export_after_run(request.out_dir);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 1;
}

}  // namespace ddsbot::launcher
