// `ddsbot launch`: starts every service of a config as a child process,
// forwards their logs with a prefix, applies restart policies, and stops
// everything on Ctrl-C, SIGTERM, a failure, or the end of the run.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "config/config.hpp"
#include "ddsbot_dds/shutdown_signal.hpp"
#include "monitor.hpp"
#include "restart_policy.hpp"

namespace ddsbot::launcher {

struct LaunchOptions {
  std::optional<double> duration_s;  // simulated seconds; 0: until stopped
  std::string trace_dir;
  int domain_id = 0;
  std::string config_path;
};

inline constexpr int kExitServiceFailed = 1;

class Launcher {
 public:
  // Resolves every executable up front; throws std::invalid_argument naming the
  // service whose program is missing, before anything starts.
  Launcher(const config::Config& config, const LaunchOptions& options);
  ~Launcher();

  int run();

 private:
  struct Service {
    config::ServiceSpec spec;
    std::string executable;
    bool is_clock = false;  // the simulated plant: it ends the run at --duration
    std::unique_ptr<ChildProcess> process;
    RestartTracker restarts;
    std::optional<double> restart_at_s;
    MemoryReading memory;
    bool reported_exit = false;  // its exit was already said during the run
  };

  enum class Outcome { running, finished, failed, interrupted };

  std::vector<std::string> arguments(const Service& service) const;
  // Runs until the clock finishes, a service fails for good, or a signal.
  Outcome supervise(const Monitor& monitor, const dds::ShutdownSignal& shutdown);
  Outcome handle_exit(Service& service, double t_s);
  void wait_for_output(int timeout_ms);
  void sample_memory();
  void start(Service& service);
  void forward_output(Service& service);
  void stop_all();
  double now_s() const;

  const config::Config& config_;
  LaunchOptions options_;
  std::vector<Service> services_;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace ddsbot::launcher
