#include "commands/check.hpp"

#include <cstdio>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "commands/graph.hpp"
#include "commands/launch.hpp"
#include "commands/permission_coverage.hpp"
#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_config/config_loader.hpp"
#include "ddsbot_dds/keystore.hpp"
#include "ddsbot_node/run_id.hpp"
#include "ddsbot_node/topics.hpp"
#include "launch/config_handoff.hpp"

namespace ddsbot::launcher {
namespace {

// With dds.security.keys: each service's permissions cover the topics its
// program declares (its --print-io) and its status, in a run's partition.
// prepare_graph has already checked every file's signature and dates.
void check_permissions(const PreparedGraph& graph) {
  const std::string& keys = graph.config.dds.security.keys;
  if (keys.empty()) return;
  std::vector<config::ConfigError> errors;
  const ConfigHandoff handoff(graph.config);
  const std::string partition = partition_of("check");
  for (const PreparedService& service : graph.services) {
    const ServiceTopics topics = service_topics(service, handoff);
    std::vector<std::string> writes = topics.writes, reads = topics.reads;
    writes.push_back(topics::kStatus);
    reads.push_back(topics::kStatus);
    const std::string path = dds::keystore::files_for(keys, service.spec.name).permissions;
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    std::vector<std::string> missing;
    try {
      missing = uncovered(granted_topics(text.str()), writes, reads, partition);
    } catch (const std::invalid_argument& e) {
      missing = {e.what()};
    }
    if (missing.empty()) continue;
    std::string list;
    for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
    errors.push_back(config::ConfigError{
        path, 0, 0, "dds.security.keys",
        "identity '" + service.spec.name + "' is not granted what " + service.spec.executable +
            " declares: " + list + "; make the grants again with `ddsbot keys init " + keys +
            " --config " + graph.config.path + " --force`"});
  }
  if (!errors.empty()) throw config::ConfigErrors(std::move(errors));
}

}  // namespace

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
  check_permissions(graph);
  if (request.effective) std::fputs(config::to_yaml(graph.config).c_str(), stdout);
  std::printf("%s: ok (%zu services in mode %s)\n", request.graph.config_path.c_str(),
              graph.services.size(), config::to_string(graph.config.mode));
  return 0;
}

}  // namespace ddsbot::launcher
