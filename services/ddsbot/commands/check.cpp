#include "commands/check.hpp"

#include <cstdio>

#include "commands/launch.hpp"
#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_config/config_loader.hpp"

namespace ddsbot::launcher {

CLI::App* add_check_command(CLI::App& app, CheckRequest& request) {
  CLI::App* check =
      app.add_subcommand("check", "validate a config as launch would, and start nothing");
  add_graph_options(*check, request.graph);
  check->add_flag("--effective", request.effective,
                  "print the effective config: every key, defaults filled in");
  return check;
}

int run_check(const CheckRequest& request) {
  const PreparedGraph graph = prepare_graph(request.graph);
  if (request.effective) std::fputs(config::to_yaml(graph.config).c_str(), stdout);
  std::printf("%s: ok (%zu services in mode %s)\n", request.graph.config_path.c_str(),
              graph.services.size(), config::to_string(graph.config.mode));
  return 0;
}

}  // namespace ddsbot::launcher
