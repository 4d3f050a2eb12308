#include "ddsbot_node/service_main.hpp"

#include "ddsbot_node/graph_network.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>

#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_config/config_loader.hpp"
#include "ddsbot_dds/network.hpp"
#include "ddsbot_dds/process_exit.hpp"
#include "ddsbot_node/log.hpp"
#include "ddsbot_node/memory_lock.hpp"
#include "ddsbot_node/run_id.hpp"
#include "ddsbot_node/service_roster.hpp"

namespace ddsbot {

ServiceMain::ServiceMain(const std::string& description, const std::string& default_name)
    : app_(description), name_(default_name) {
  app_.add_option("-c,--config", config_path_, "graph config file (YAML)")->required();
  app_.add_option("-n,--name", name_, "service name, as in the config's services list")
      ->capture_default_str();
  app_.add_option("--domain", domain_override_,
                  "DDS domain id (default: DDSBOT_DOMAIN_ID, else the config's dds.domain_id)")
      ->check(CLI::Range(0, config::kMaxDomainId));
  app_.add_option("--mode", mode_override_, "override the config's mode")
      ->check(CLI::IsMember(config::enum_names<config::Mode>()));
  app_.add_option("--trace-dir", trace_dir_, "write a CSV trace into this folder");
  app_.add_option("--run-id", run_id_,
                  "join this run's DDS partition (the launcher passes its run id; default: the "
                  "default partition)")
      ->check([](const std::string& id) { return check_run_id(id); });
  app_.add_flag("--lock-memory", lock_memory_,
                "lock this process's memory (mlockall), as `ddsbot launch --lock-memory` asks");
  app_.add_option("--restart", restart_,
                  "how many times the launcher restarted this service: traces are appended to, "
                  "state is resumed")
      ->check(CLI::NonNegativeNumber);
  app_.add_option("--launch-changes", launch_changes_,
                  "how many `launch --set` changes the launcher wrote before the run: a service "
                  "that applies them is READY only once it has them (the launcher passes it)")
      ->check(CLI::NonNegativeNumber);
  app_.add_option("--ready-timeout", ready_timeout_s_,
                  "fail unless READY within this many seconds, saying what it waits for (0: "
                  "wait as long as it takes)")
      ->check(CLI::Range(0.0, 3600.0));
  app_.add_flag("--print-io", print_io_,
                "print the topics this service reads and writes, as JSON, and exit: its node "
                "is built on a test bus, with no DDS and no hardware (`ddsbot graph`)");
  app_.add_option("--wait-for", wait_for_,
                  "the clock also waits for READY from these services (the launcher passes "
                  "itself)");
}

namespace {
// Every service of a graph whose recorder or bridge takes batches sends
// them (the recorder its own too: a participant's reader matches its
// writer, which the recorder counts), on the bus of --print-io only declared.
void batch_if_graph_does(const config::Config& config, NodeIo& io) {
  if (!io.context().in_graph) return;
  const GraphBatches batches = graph_batches(config);
  if (batches.for_recorder) io.batch_for_recorder();
  if (batches.for_live_view) io.batch_for_live_view(config.bridge.max_rate_hz);
}
}  // namespace

int ServiceMain::print_io(const config::Config& config, const ServiceContext& context,
                          const MakeNode& make) {
  try {
    TestBus bus;
    NodeIo io(bus, context);
    batch_if_graph_does(config, io);
    const std::unique_ptr<Node> node = make(config, io);
    const auto list = [](const std::vector<std::string>& topics) {
      std::string out;
      for (const std::string& t : topics) out += (out.empty() ? "\"" : ", \"") + t + "\"";
      return "[" + out + "]";
    };
    std::printf("{\"service\": \"%s\", \"reads\": %s, \"writes\": %s}\n", name_.c_str(),
                list(io.reads()).c_str(), list(io.writes()).c_str());
    return 0;
  } catch (...) {
    return exit_code_of_current_exception();
  }
}

std::optional<int> ServiceMain::parse(int argc, char** argv) {
  try {
    app_.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app_.exit(e);
    return code == 0 ? 0 : kExitConfigError;
  }
  return std::nullopt;
}

int ServiceMain::run_in_graph(const config::Config& config, const ServiceContext& context,
                              const MakeNode& make) {
  try {
    Reactor reactor;  // first, so that it outlives the readers it listens to
    dds::Participant participant(config.dds.domain_id, name_, partition_of(run_id_), restart_ > 0,
                                 graph_network(config, name_));
    dds::Waiter waiter(shutdown_);
    waiter.attach(participant.conflict_condition());
    waiter.attach(reactor.missed());
    StatusReporter status(participant, name_);
    status.report(msg::SERVICE_STARTING);
    NodeIo io(participant, waiter, reactor, context);
    batch_if_graph_does(config, io);
    Lifecycle lifecycle(config, participant, shutdown_, waiter, reactor, status, io, wait_for_);
    try {
      const std::unique_ptr<Node> node = make(config, io);
      return lifecycle.run(*node);
    } catch (const ConfigRefused& e) {
      return lifecycle.fail(e.what(), kExitConfigError);
    } catch (const std::exception& e) {
      return lifecycle.fail(e.what());
    }
  } catch (...) {
    return exit_code_of_current_exception();
  }
}

int ServiceMain::run(int argc, char** argv, const MakeNode& make) {
  // Lines reach the launcher's pipe as they are written.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  if (auto code = parse(argc, argv)) return *code;
  config::Config config;
  try {
    config = config::load_effective_config(config_path_, mode_override_, domain_override_);
  } catch (...) {
    return exit_code_of_current_exception();
  }
  ServiceContext context;
  context.describe_only = print_io_;
  context.name = name_;
  context.run_id = run_id_;
  context.ready_timeout_s = ready_timeout_s_;
  context.restart = restart_;
  context.launch_changes = launch_changes_;
  context.trace_dir = trace_dir_.empty() ? config.run.trace_dir : trace_dir_;
  context.duration_s = config.run.duration_s;
  for (const config::ServiceSpec& spec : config.services) {
    if (spec.name == name_ && config::runs_in_mode(spec, config.mode)) {
      context.clock = spec.clock;
      context.in_graph = true;
    }
  }
  if (print_io_) return print_io(config, context, make);
  if (lock_memory_) {
    // Before the participant, so that Fast DDS's pools are locked as they are made.
    const std::string refused = lock_memory();
    if (refused.empty()) {
      log::info("memory locked (mlockall)");
    } else {
      log::warn("--lock-memory: %s; running unlocked", refused.c_str());
    }
  }
  dds::end_process(run_in_graph(config, context, make));
}

}  // namespace ddsbot
