// `ddsbot launch`: starts every service of a config as a child process,
// forwards their logs with a prefix, applies restart policies, and stops
// everything on Ctrl-C, SIGTERM, a failure, or the end of the run.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "launch/child_process.hpp"
#include "launch/port_tombstones.hpp"
#include "ddsbot_config/config.hpp"
#include "launch/config_handoff.hpp"
#include "ddsbot_dds/network.hpp"
#include "ddsbot_dds/shutdown_signal.hpp"
#include "launch/graph_check.hpp"
#include "launch/monitor.hpp"
#include "launch/restart_policy.hpp"
#include "launch/rss_history.hpp"

namespace ddsbot::launcher {

inline constexpr int kExitServiceFailed = 1;

class Launcher {
 public:
  // `graph` comes from prepare_graph(): validated, every program found.
  Launcher(PreparedGraph graph, std::string run_id, const Scheduling& scheduling = {});
  ~Launcher();

  int run();
  // After run(): the run's summary, as `--summary-json` writes it.
  const nlohmann::json& report() const { return report_; }

 private:
  struct Service {
    config::ServiceSpec spec;
    std::string executable;
    std::unique_ptr<ChildProcess> process;
    RestartTracker restarts;
    std::optional<double> restart_at_s;
    MemoryReading memory;
    RssHistory rss;  // for the RSS at a tenth of the run
    bool reported_exit = false;  // its exit was already said during the run
    std::vector<int> pids;             // every process it had, in order
    std::set<std::string> port_locks;  // its shared-memory ports' (port_tombstones.hpp)
    double started_s = 0.0;            // when its current process started
    double next_port_look_s = 0.0;
    nlohmann::json exits = nlohmann::json::array();  // how each ended (the summary's)
  };
  void record_exit(Service& service, const ExitInfo& exit, bool while_stopping);
  nlohmann::json services_json() const;

  enum class Outcome { running, finished, failed, interrupted };

  std::vector<std::string> arguments(const Service& service) const;
  // Runs until the clock finishes, a service fails for good, or a signal.
  Outcome supervise(Monitor& monitor, const dds::ShutdownSignal& shutdown);
  Outcome check_startup(const MonitorSnapshot& snap, double t_s);
  Outcome handle_exit(Service& service, double t_s, const MonitorSnapshot& snap);
  Outcome check_summary(Monitor& monitor, Outcome outcome);
  // Output or an exit of a service, or `news_fd` readable (the monitor's).
  void wait_for_output(int timeout_ms, int news_fd = -1);
  void sample_memory(double sim_s);
  void start(Service& service);
  void forward_output(Service& service);
  // SIGTERM to every service, SIGKILL to any left after the grace; true if
  // one failed. A clock that said FINISHED (`clock_finishing`) is not
  // signalled: it is delivering its last samples while the others stop.
  bool stop_all(bool clock_finishing);
  std::unique_ptr<ChildProcess> start_discovery_server(const dds::Network& network);
  // What killed processes (`left_by`) left in /dev/shm, removed and said
  // (shm_cleanup.hpp): the summary's entry.
  // at_end: once every process of the run is gone (clean_fastdds_shm_at_end).
  nlohmann::json clean_shared_memory(const char* left_by, bool at_end);
  void stop_discovery_server(ChildProcess& server);
  double now_s() const;

  config::Config config_;
  std::vector<LiveChange> changes_;
  std::string name_;                          // in the run's status
  std::vector<std::string> clock_waits_for_;  // if the clock is here
  bool clock_here_ = false;                   // the clock is one of this launcher's services
  std::string run_id_;
  Scheduling scheduling_;
  // By SchedulingRole: off the control path, on it, the clock.
  std::array<PreparedScheduling, 3> prepared_scheduling_;
  ConfigHandoff handoff_;
  std::vector<Service> services_;
  std::vector<RestartRecord> restart_log_;
  std::filesystem::path discovery_profile_;  // the discovery server's XML, while it runs
  std::chrono::steady_clock::time_point started_;
  bool told_not_ready_ = false;
  // What went wrong, as said: the summary's "problems".
  void problem(const char* format, ...) __attribute__((format(printf, 2, 3)));
  std::vector<std::string> problems_;
  PortTombstones port_tombstones_;  // dead services' ports, until the run's end
  nlohmann::json report_;
};

}  // namespace ddsbot::launcher
