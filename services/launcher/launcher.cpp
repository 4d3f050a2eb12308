#include "launcher.hpp"

#include <poll.h>
#include <signal.h>

#include <cstdarg>
#include <cstdio>
#include <stdexcept>

#include "config/config_loader.hpp"
#include "ddsbot_common/service_main.hpp"
#include "ddsbot_common/service_roster.hpp"
#include "ddsbot_dds/participant.hpp"
#include "ddsbot_dds/shutdown_signal.hpp"
#include "monitor.hpp"

namespace ddsbot::launcher {

namespace {
constexpr const char* kClockExecutable = "ddsbot-plant";
constexpr double kStopGraceS = 1.5;  // SIGTERM, then SIGKILL: all gone within 2 s

void say(const char* format, ...) __attribute__((format(printf, 1, 2)));
void say(const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::fputs("[launch] ", stdout);
  std::vprintf(format, args);
  std::fputc('\n', stdout);
  std::fflush(stdout);
  va_end(args);
}
}  // namespace

Launcher::Launcher(const config::Config& config, const LaunchOptions& options)
    : config_(config), options_(options), started_(std::chrono::steady_clock::now()) {
  for (std::size_t i = 0; i < config.services.size(); ++i) {
    const config::ServiceSpec& spec = config.services[i];
    if (!runs_in_mode(spec, config.mode)) continue;
    const std::optional<std::string> path = find_executable(spec.executable);
    if (!path) {
      throw std::invalid_argument(config.path + ": services[" + std::to_string(i) +
                                  "].executable: program '" + spec.executable +
                                  "' not found next to the launcher or on PATH");
    }
    const bool is_clock = spec.executable == kClockExecutable;
    services_.push_back(
        Service{spec, *path, is_clock, nullptr, RestartTracker(spec), {}, {}, false});
  }
  if (services_.empty()) {
    throw std::invalid_argument(config.path + ": services: none runs in mode '" +
                                config::to_string(config.mode) + "'");
  }
}

Launcher::~Launcher() = default;

double Launcher::now_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

std::vector<std::string> Launcher::arguments(const Service& service) const {
  std::vector<std::string> args{"--config", options_.config_path,
                                "--name",   service.spec.name,
                                "--domain", std::to_string(options_.domain_id)};
  if (!options_.trace_dir.empty()) {
    args.push_back("--trace-dir");
    args.push_back(options_.trace_dir);
  }
  if (service.is_clock) {
    args.push_back("--wait-for");
    args.push_back("launcher");
    if (options_.duration_s && *options_.duration_s > 0.0) {
      args.push_back("--until");
      args.push_back(std::to_string(*options_.duration_s));
    }
  }
  args.insert(args.end(), service.spec.args.begin(), service.spec.args.end());
  return args;
}

void Launcher::start(Service& service) {
  service.process = std::make_unique<ChildProcess>(service.executable, arguments(service));
  service.restart_at_s.reset();
  service.reported_exit = false;
  say("started %s (pid %d)", service.spec.name.c_str(), service.process->pid());
}

void Launcher::forward_output(Service& service) {
  if (!service.process) return;
  std::vector<std::string> lines;
  service.process->read_output(lines);
  for (const std::string& line : lines) {
    std::printf("[%s] %s\n", service.spec.name.c_str(), line.c_str());
  }
  if (!lines.empty()) std::fflush(stdout);
}

void Launcher::stop_all() {
  for (Service& service : services_) {
    if (service.process && service.process->running()) service.process->send_signal(SIGTERM);
  }
  const double deadline_s = now_s() + kStopGraceS;
  bool killed = false;
  for (;;) {
    std::vector<pollfd> fds;
    bool any_running = false;
    for (Service& service : services_) {
      forward_output(service);
      if (!service.process || service.process->poll_exit()) continue;
      any_running = true;
      if (service.process->output_fd() >= 0) {
        fds.push_back(pollfd{service.process->output_fd(), POLLIN, 0});
      }
    }
    if (!any_running) break;
    if (!killed && now_s() >= deadline_s) {
      killed = true;
      for (Service& service : services_) {
        if (service.process && service.process->running()) {
          say("%s did not stop within %.1f s: killing it", service.spec.name.c_str(), kStopGraceS);
          service.process->send_signal(SIGKILL);
        }
      }
    }
    // A child's pipe closes as it exits; the short timeout covers the moment
    // between the pipe closing and the process becoming reapable.
    poll(fds.data(), fds.size(), fds.empty() ? 5 : 50);
  }
  for (Service& service : services_) {
    forward_output(service);
    if (service.process && service.process->exit_info() && service.process->exit_info()->failed() &&
        !service.reported_exit) {
      say("%s %s while stopping", service.spec.name.c_str(),
          service.process->exit_info()->describe().c_str());
    }
  }
}

void Launcher::wait_for_output(int timeout_ms) {
  std::vector<pollfd> fds;
  for (Service& service : services_) {
    if (service.process && service.process->output_fd() >= 0) {
      fds.push_back(pollfd{service.process->output_fd(), POLLIN, 0});
    }
  }
  poll(fds.data(), fds.size(), timeout_ms);
  for (Service& service : services_) forward_output(service);
}

void Launcher::sample_memory() {
  for (Service& service : services_) {
    if (!service.process || !service.process->running()) continue;
    // A zombie reports no VmRSS: keep the last reading of the live process.
    if (auto reading = read_memory(service.process->pid()); reading && reading->rss_kib > 0) {
      service.memory.rss_kib = reading->rss_kib;
      service.memory.peak_rss_kib = std::max(service.memory.peak_rss_kib, reading->peak_rss_kib);
    }
  }
}

Launcher::Outcome Launcher::handle_exit(Service& service, double t_s) {
  forward_output(service);
  service.reported_exit = true;
  const ExitInfo exit = *service.process->exit_info();
  if (service.is_clock && !exit.failed()) return Outcome::finished;
  say("%s %s", service.spec.name.c_str(), exit.describe().c_str());
  const RestartDecision decision = service.restarts.on_exit(exit);
  if (!decision.restart) {
    say("%s failed (%s): stopping everything", service.spec.name.c_str(), decision.reason.c_str());
    return Outcome::failed;
  }
  say("restarting %s in %.2f s (restart %d of %d)", service.spec.name.c_str(), decision.delay_s,
      service.restarts.restarts(), service.spec.max_restarts);
  service.restart_at_s = t_s + decision.delay_s;
  return Outcome::running;
}

Launcher::Outcome Launcher::supervise(const Monitor& monitor, const dds::ShutdownSignal& shutdown) {
  const double duration_s = options_.duration_s.value_or(0.0);
  const bool has_clock =
      std::any_of(services_.begin(), services_.end(), [](const Service& s) { return s.is_clock; });
  bool announced_ready = false;
  double next_memory_s = 0.0;
  while (!shutdown.requested()) {
    wait_for_output(20);
    const double t_s = now_s();
    if (t_s >= next_memory_s) {
      next_memory_s = t_s + 0.2;
      sample_memory();
    }
    const MonitorSnapshot snap = monitor.snapshot();
    if (!announced_ready && snap.ready_after_s) {
      announced_ready = true;
      say("all services ready after %.0f ms", 1e3 * *snap.ready_after_s);
    }
    Outcome outcome = Outcome::running;
    for (Service& service : services_) {
      if (service.restart_at_s && t_s >= *service.restart_at_s) start(service);
      if (!service.process || !service.process->running() || !service.process->poll_exit()) {
        continue;
      }
      const Outcome exit_outcome = handle_exit(service, t_s);
      if (exit_outcome != Outcome::running && outcome != Outcome::failed) outcome = exit_outcome;
    }
    // Without a simulated clock (hardware), the launcher ends the run itself.
    if (!has_clock && duration_s > 0.0 && snap.sim_s >= duration_s) outcome = Outcome::finished;
    if (outcome != Outcome::running) return outcome;
  }
  return Outcome::interrupted;
}

int Launcher::run() {
  dds::ShutdownSignal shutdown;
  dds::Participant participant(options_.domain_id, "launcher");
  auto monitor = std::make_unique<Monitor>(participant, shutdown, config_);
  const double duration_s = options_.duration_s.value_or(0.0);
  char span[64] = "until Ctrl-C";
  if (duration_s > 0.0) std::snprintf(span, sizeof span, "for %.2f simulated s", duration_s);
  say("%s: %zu services, mode %s, domain %d, %s", options_.config_path.c_str(), services_.size(),
      config::to_string(config_.mode), options_.domain_id, span);
  for (Service& service : services_) start(service);

  const Outcome outcome = supervise(*monitor, shutdown);
  if (outcome == Outcome::finished) {
    const auto last_tick =
        static_cast<std::uint64_t>(std::llround(duration_s / config_.robot.sample_period_s));
    if (!monitor->wait_for_tick(last_tick, std::chrono::seconds(2))) {
      say("warning: the summary misses samples up to tick %llu",
          static_cast<unsigned long long>(last_tick));
    }
  }
  const int signal_number = shutdown.signal_number();
  if (signal_number != 0) say("%s: stopping every service", strsignal(signal_number));
  std::vector<ProcessMemory> memory;
  for (const Service& service : services_) {
    memory.push_back(
        ProcessMemory{service.spec.name, service.memory.rss_kib, service.memory.peak_rss_kib});
  }
  stop_all();
  shutdown.request();
  const MonitorSnapshot snap = monitor->snapshot();
  std::string table;
  monitor->with_summary([&](RunSummary& summary) {
    summary.set_memory(memory);
    table = summary.format();
  });
  monitor.reset();
  std::fputs(table.c_str(), stdout);
  for (const std::string& failure : snap.failures) say("reported failure: %s", failure.c_str());
  if (outcome == Outcome::failed) {
    say("run failed");
    return kExitServiceFailed;
  }
  if (signal_number != 0) return 128 + signal_number;
  say("run complete");
  return 0;
}

}  // namespace ddsbot::launcher
