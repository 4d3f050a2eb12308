// The one way a ddsbot service runs: its main() names the service, adds its
// own options, and says how to build its node; ServiceMain owns signals, the
// command line, the config (validated once: any error exits 2 before
// anything starts), the participant, the lifecycle and the try/catch.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ddsbot_config/config.hpp"
#include "ddsbot_config/effective_config.hpp"
#include "ddsbot_dds/shutdown_signal.hpp"
#include "ddsbot_node/lifecycle.hpp"
#include "ddsbot_node/node.hpp"
#include "ddsbot_node/node_io.hpp"

namespace ddsbot {

class ServiceMain {
 public:
  // Builds the node from the validated config; may throw (start-up only).
  using MakeNode = std::function<std::unique_ptr<Node>(const config::Config&, NodeIo&)>;

  // Construct it first thing in main(): it blocks SIGINT and SIGTERM before
  // any thread exists.
  ServiceMain(const std::string& description, const std::string& default_name);

  // Add service-specific options before run().
  CLI::App& cli() { return app_; }
  // Returns only for --help, --print-io or a bad command line or config;
  // a service that joined the graph ends the process with its exit code
  // (dds::end_process) once its participant is gone.
  int run(int argc, char** argv, const MakeNode& make);

 private:
  std::optional<int> parse(int argc, char** argv);
  int print_io(const config::Config& config, const ServiceContext& context, const MakeNode& make);
  int run_in_graph(const config::Config& config, const ServiceContext& context,
                   const MakeNode& make);

  dds::ShutdownSignal shutdown_;
  CLI::App app_;
  std::string config_path_;
  std::string name_;
  std::optional<int> domain_override_;
  std::optional<std::string> mode_override_;
  std::string trace_dir_;
  std::string run_id_;
  int restart_ = 0;
  double ready_timeout_s_ = 0.0;
  int launch_changes_ = 0;
  bool print_io_ = false;
  bool lock_memory_ = false;
  std::vector<std::string> wait_for_;
};

}  // namespace ddsbot
