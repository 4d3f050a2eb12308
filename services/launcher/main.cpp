// ddsbot: the command-line front end. `ddsbot launch CONFIG` runs a graph;
// `ddsbot check CONFIG` only validates it.
#include <signal.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "config/config_loader.hpp"
#include "ddsbot_common/service_main.hpp"
#include "launcher.hpp"

namespace {

int launch(const std::string& config_path, std::optional<double> duration_s,
           const std::optional<std::string>& mode, std::optional<int> domain,
           const std::string& trace_dir) {
  using namespace ddsbot;
  config::Config config;
  try {
    config = load_effective_config(config_path, mode, domain);
    launcher::LaunchOptions options;
    options.config_path = config_path;
    options.domain_id = config.domain_id;
    options.duration_s = duration_s ? duration_s : std::optional<double>(config.run.duration_s);
    options.trace_dir = trace_dir.empty() ? config.run.trace_dir : trace_dir;
    launcher::Launcher launcher(config, options);
    return launcher.run();
  } catch (const config::ConfigErrors& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitConfigError;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitConfigError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitRuntimeError;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // SIGCHLD is reaped by polling; block nothing else here: the launcher's
  // ShutdownSignal takes SIGINT and SIGTERM.
  CLI::App app("ddsbot: a differential-drive robot as a graph of Fast DDS services");
  app.require_subcommand(1);

  std::string config_path;
  std::optional<double> duration_s;
  std::optional<std::string> mode;
  std::optional<int> domain;
  std::string trace_dir;
  CLI::App* launch_cmd = app.add_subcommand("launch", "start every service of a config");
  launch_cmd->add_option("config", config_path, "graph config, e.g. config/sim.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  launch_cmd
      ->add_option("-d,--duration", duration_s,
                   "simulated seconds to run, then print the summary and exit "
                   "(default: run.duration_s; 0: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  launch_cmd->add_option("--mode", mode, "override the config's mode")
      ->check(CLI::IsMember({"simulated", "hardware"}));
  launch_cmd
      ->add_option("--domain", domain, "DDS domain id (default: DDSBOT_DOMAIN_ID, else config)")
      ->check(CLI::Range(0, 232));
  launch_cmd->add_option("--trace-dir", trace_dir, "services write CSV traces into this folder");

  std::string check_path;
  CLI::App* check_cmd = app.add_subcommand("check", "validate a config and exit");
  check_cmd->add_option("config", check_path, "graph config")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : ddsbot::kExitConfigError;
  }
  if (*check_cmd) {
    try {
      const auto config = ddsbot::config::load_config(check_path);
      std::printf("%s: ok (%zu services)\n", check_path.c_str(), config.services.size());
      return 0;
    } catch (const ddsbot::config::ConfigErrors& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return ddsbot::kExitConfigError;
    }
  }
  return launch(config_path, duration_s, mode, domain, trace_dir);
}
