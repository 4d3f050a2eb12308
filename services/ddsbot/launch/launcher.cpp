#include "launch/launcher.hpp"

#include "ddsbot_node/graph_network.hpp"
#include "ddsbot_node/run_registry.hpp"
#include "ddsbot_node/topics.hpp"
#include "msg/ParameterPubSubTypes.h"

#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_core/stamp.hpp"
#include "ddsbot_dds/discovery_server.hpp"
#include "ddsbot_dds/participant.hpp"
#include "ddsbot_dds/shutdown_signal.hpp"
#include "ddsbot_node/run_id.hpp"
#include "ddsbot_node/service_roster.hpp"
#include "launch/monitor.hpp"
#include "launch/shm_cleanup.hpp"

namespace ddsbot::launcher {

namespace {
SchedulingRole role_of(const config::ServiceSpec& spec) {
  if (spec.clock) return SchedulingRole::clock;
  return spec.control_path ? SchedulingRole::control_path : SchedulingRole::off_path;
}

constexpr double kStopGraceS = 1.5;  // SIGTERM, then SIGKILL: all gone within 2 s
// The clock gives up on a silent service after run.startup_timeout_s and
// says why; the launcher waits a little longer, then names them itself.
constexpr double kStartupGraceS = 1.0;

std::string vformat(const char* format, va_list args) {
  char text[1024];
  std::vsnprintf(text, sizeof text, format, args);
  return text;
}

void say(const char* format, ...) __attribute__((format(printf, 1, 2)));
void say(const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::printf("[launch] %s\n", vformat(format, args).c_str());
  std::fflush(stdout);
  va_end(args);
}

// The launcher hears the graph over UDP even where its services share memory
// (dds.transport: automatic). A Fast DDS 2.9.1 shared-memory port is guarded
// by an interprocess mutex that does not survive its holder: a service killed
// while it pushes into a port leaves it locked, and that port's listener and
// its writers stall for the lock's timeout (1 s) before each makes the port
// anew. A launcher on shared memory once lost every tick after such a kill,
// and reported failed a run that went on. Over UDP a dead sender holds
// nothing of the reader's. dds.transport: shm has no UDP to fall back on.
dds::Network launcher_network(dds::Network graph) {
  if (!graph.shared_memory_only) graph.shared_memory = false;
  return graph;
}
}  // namespace

void Launcher::problem(const char* format, ...) {
  va_list args;
  va_start(args, format);
  const std::string text = vformat(format, args);
  va_end(args);
  problems_.push_back(text);
  std::printf("[launch] %s\n", text.c_str());
  std::fflush(stdout);
}

Launcher::Launcher(PreparedGraph graph, std::string run_id, const Scheduling& scheduling)
    : config_(std::move(graph.config)),
      changes_(std::move(graph.changes)),
      name_(std::move(graph.launcher)),
      clock_waits_for_(std::move(graph.clock_waits_for)),
      run_id_(std::move(run_id)),
      scheduling_(scheduling),
      // Indexed by SchedulingRole, in its order.
      prepared_scheduling_{PreparedScheduling(scheduling.for_role(SchedulingRole::off_path)),
                           PreparedScheduling(scheduling.for_role(SchedulingRole::control_path)),
                           PreparedScheduling(scheduling.for_role(SchedulingRole::clock))},
      handoff_(config_),
      started_(std::chrono::steady_clock::now()) {
  for (PreparedService& prepared : graph.services) {
    clock_here_ = clock_here_ || prepared.spec.clock;
    services_.push_back(Service{prepared.spec,
                                prepared.executable,
                                nullptr,
                                RestartTracker(prepared.spec),
                                {},
                                {},
                                {},
                                false,
                                {},
                                nlohmann::json::array()});
  }
  if (services_.empty()) {
    throw std::invalid_argument(config_.path + ": services: none runs in mode '" +
                                config::to_string(config_.mode) + "'");
  }
}

Launcher::~Launcher() = default;

double Launcher::now_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

std::vector<std::string> Launcher::arguments(const Service& service) const {
  // The handed-off config already holds the mode, the duration and the trace
  // folder; the domain goes explicitly, so no environment can change it.
  std::vector<std::string> args{"--config", handoff_.path(),
                                "--name",   service.spec.name,
                                "--domain", std::to_string(config_.dds.domain_id),
                                "--run-id", run_id_};
  if (service.restarts.restarts() > 0) {
    args.push_back("--restart");
    args.push_back(std::to_string(service.restarts.restarts()));
  }
  if (service.spec.clock) {
    // Every machine's launcher, so that none of their summaries misses a tick.
    for (const std::string& name : clock_waits_for_) {
      args.push_back("--wait-for");
      args.push_back(name);
    }
  }
  if (scheduling_.lock_memory) args.push_back("--lock-memory");
  if (!changes_.empty()) {
    args.push_back("--launch-changes");
    args.push_back(std::to_string(changes_.size()));
  }
  args.insert(args.end(), service.spec.args.begin(), service.spec.args.end());
  return args;
}

void Launcher::start(Service& service) {
  service.process = std::make_unique<ChildProcess>(
      service.executable, arguments(service),
      scheduling_.any() ? &prepared_scheduling_[static_cast<std::size_t>(role_of(service.spec))]
                        : nullptr,
      handoff_.fd());
  service.restart_at_s.reset();
  service.reported_exit = false;
  service.started_s = now_s();
  service.pids.push_back(service.process->pid());
  say("started %s (pid %d)", service.spec.name.c_str(), service.process->pid());
}

void Launcher::record_exit(Service& service, const ExitInfo& exit, bool while_stopping) {
  service.exits.push_back({{"at_s", now_s()},
                           {"signaled", exit.signaled},
                           {"code", exit.code},
                           {"describe", exit.describe()},
                           {"while_stopping", while_stopping}});
}

nlohmann::json Launcher::services_json() const {
  nlohmann::json out = nlohmann::json::array();
  for (const Service& service : services_) {
    out.push_back({{"name", service.spec.name},
                   {"executable", service.spec.executable},
                   {"pids", service.pids},
                   {"restarts", service.restarts.restarts()},
                   {"exits", service.exits}});
  }
  return out;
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

bool Launcher::stop_all(bool clock_finishing) {
  const auto spared = [clock_finishing](const Service& service) {
    return clock_finishing && service.spec.clock;
  };
  for (Service& service : services_) {
    if (service.process && service.process->running() && !spared(service)) {
      service.process->send_signal(SIGTERM);
    }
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
      service.process->add_poll_fds(fds);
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
    // Without exit descriptors (add_poll_fds), the short timeout covers the
    // moment between a pipe closing and its process becoming reapable.
    poll(fds.data(), fds.size(), fds.empty() ? 5 : 50);
  }
  bool failed = false;
  for (Service& service : services_) {
    forward_output(service);
    if (!service.process || !service.process->exit_info() || service.reported_exit) continue;
    const ExitInfo& exit = *service.process->exit_info();
    if (spared(service)) {
      // It ended on its own, unless the grace ran out (then SIGKILL).
      record_exit(service, exit, false);
      if (exit.failed()) {
        problem("%s %s after it finished", service.spec.name.c_str(), exit.describe().c_str());
        failed = true;
      }
      continue;
    }
    record_exit(service, exit, true);
    // Stopping on the launcher's SIGTERM is the clean answer to it.
    if (exit.failed() && !exit.stopped_by(SIGTERM)) {
      problem("%s %s while stopping", service.spec.name.c_str(), exit.describe().c_str());
    }
  }
  return failed;
}

void Launcher::wait_for_output(int timeout_ms, int news_fd) {
  std::vector<pollfd> fds;
  for (Service& service : services_) {
    if (service.process) service.process->add_poll_fds(fds);
  }
  if (news_fd >= 0) fds.push_back(pollfd{news_fd, POLLIN, 0});
  poll(fds.data(), fds.size(), timeout_ms);
  if (news_fd >= 0 && (fds.back().revents & POLLIN) != 0) {
    std::uint64_t count = 0;
    (void)!read(news_fd, &count, sizeof count);
  }
  for (Service& service : services_) forward_output(service);
}

void Launcher::sample_memory(double sim_s) {
  for (Service& service : services_) {
    if (!service.process || !service.process->running()) continue;
    // A zombie reports no VmRSS: keep the last reading of the live process.
    if (auto reading = read_memory(service.process->pid()); reading && reading->rss_kib > 0) {
      service.memory.rss_kib = reading->rss_kib;
      service.memory.peak_rss_kib = std::max(service.memory.peak_rss_kib, reading->peak_rss_kib);
      service.rss.add(sim_s, reading->rss_kib);
    }
  }
}

Launcher::Outcome Launcher::check_startup(const MonitorSnapshot& snap, double t_s) {
  if (snap.ready_after_s || told_not_ready_) return Outcome::running;
  if (t_s < config_.run.startup_timeout_s + kStartupGraceS) return Outcome::running;
  told_not_ready_ = true;
  problem("no READY within %.1f s from: %s", config_.run.startup_timeout_s,
          join(snap.not_ready).c_str());
  return Outcome::failed;
}

Launcher::Outcome Launcher::handle_exit(Service& service, double t_s, const MonitorSnapshot& snap) {
  forward_output(service);
  service.reported_exit = true;
  const ExitInfo exit = *service.process->exit_info();
  record_exit(service, exit, false);
  // The clock exits 0 only once it has reached the run's end.
  if (service.spec.clock && !exit.failed()) return Outcome::finished;
  say("%s %s", service.spec.name.c_str(), exit.describe().c_str());
  if (exit.stopped_by(SIGTERM) || exit.stopped_by(SIGINT)) {
    problem("%s was stopped by a signal the launcher did not send", service.spec.name.c_str());
  }
  if (service.spec.clock) {
    problem("the clock stopped at sim time %.2f s of %.2f s: the run did not reach its end",
            snap.sim_s, config_.run.duration_s);
  }
  const RestartDecision decision = service.restarts.on_exit(exit);
  if (!decision.restart) {
    problem("%s failed (%s): stopping everything", service.spec.name.c_str(),
            decision.reason.c_str());
    return Outcome::failed;
  }
  say("restarting %s in %.2f s (restart %d of %d)", service.spec.name.c_str(), decision.delay_s,
      service.restarts.restarts(), service.spec.max_restarts);
  restart_log_.push_back(RestartRecord{service.spec.name, t_s, exit.describe()});
  service.restart_at_s = t_s + decision.delay_s;
  return Outcome::running;
}

// How long after a service's start its port locks are looked for at every
// turn of the supervision loop (20 ms).
constexpr double kPortLookWindowS = 2.0;

Launcher::Outcome Launcher::supervise(Monitor& monitor, const dds::ShutdownSignal& shutdown) {
  bool announced_ready = false;
  double next_memory_s = 0.0;
  const bool shared_memory = config_.dds.transport != config::DdsTransport::udp;
  while (!shutdown.requested()) {
    wait_for_output(20, monitor.news_fd());
    const double t_s = now_s();
    const MonitorSnapshot snap = monitor.snapshot();
    if (t_s >= next_memory_s) {
      next_memory_s = t_s + 0.2;
      sample_memory(snap.sim_s);
    }
    if (!announced_ready && snap.ready_after_s) {
      announced_ready = true;
      say("all services ready after %.0f ms", 1e3 * *snap.ready_after_s);
    }
    Outcome outcome = check_startup(snap, t_s);
    for (Service& service : services_) {
      if (service.restart_at_s && t_s >= *service.restart_at_s) {
        // Whoever resumes from it finds the graph's last estimate waiting.
        monitor.offer_resume();
        start(service);
      }
      // A participant opens its ports as it is made, in the first moments of
      // its process: looked for then at every turn, later once a second.
      if (shared_memory && service.process && service.process->running() &&
          (t_s < service.started_s + kPortLookWindowS || t_s >= service.next_port_look_s)) {
        service.next_port_look_s = t_s + 1.0;
        for (std::string& lock : port_locks_held_by(service.process->pid())) {
          service.port_locks.insert(std::move(lock));
        }
      }
      if (!service.process || !service.process->running() || !service.process->poll_exit()) {
        continue;
      }
      // Before anything restarts it (port_tombstones.hpp).
      port_tombstones_.hold(service.port_locks);
      service.port_locks.clear();
      const Outcome exit_outcome = handle_exit(service, t_s, snap);
      if (exit_outcome != Outcome::running && outcome != Outcome::failed) outcome = exit_outcome;
    }
    // The clock's FINISHED ends the run, here or on another machine. A
    // clock here is still delivering its last samples and status then: the
    // others stop meanwhile (stop_all), rather than after it is gone.
    if (outcome == Outcome::running && snap.clock_finished) outcome = Outcome::finished;
    // The clock on another machine: a failure there is this run's.
    if (!clock_here_ && outcome != Outcome::failed && !snap.failures.empty()) {
      problem("on another machine: %s", join(snap.failures).c_str());
      outcome = Outcome::failed;
    }
    if (outcome != Outcome::running) return outcome;
  }
  return Outcome::interrupted;
}

Launcher::Outcome Launcher::check_summary(Monitor& monitor, Outcome outcome) {
  if (outcome != Outcome::finished) return outcome;
  // The clock finished: the summary must hold every tick up to the last.
  const std::uint64_t last_tick =
      core::ticks_in(config_.run.duration_s, config_.robot.sample_period_ns());
  if (!monitor.wait_for_tick(last_tick, std::chrono::seconds(2))) {
    problem("the summary misses samples up to tick %llu",
            static_cast<unsigned long long>(last_tick));
    return Outcome::failed;
  }
  const MonitorSnapshot snap = monitor.snapshot();
  // On hardware a gap can be a frame lost on the wire: the link's health counts those.
  if (snap.missed_states > 0 && config_.mode == config::Mode::simulated) {
    problem("the launcher missed %llu ticks: the summary's means are incomplete",
            static_cast<unsigned long long>(snap.missed_states));
    return Outcome::failed;
  }
  return outcome;
}

std::unique_ptr<ChildProcess> Launcher::start_discovery_server(const dds::Network& network) {
  if (!config_.dds.start_discovery_server || network.discovery_server_port == 0) return nullptr;
  if (network.discovery_server_address != network.address) {
    say("the discovery server %s:%d is another host's: its launcher starts it",
        network.discovery_server_address.c_str(), network.discovery_server_port);
    return nullptr;
  }
  const std::optional<std::string> program = find_executable("fast-discovery-server");
  if (!program) {
    throw std::runtime_error(
        "fast-discovery-server not found (Debian: apt-get install "
        "fastdds-tools)");
  }
  // The server gets the graph's transport, UDPv4 on this host's address only.
  discovery_profile_ = std::filesystem::temp_directory_path() /
                       ("ddsbot-discovery-" + std::to_string(getpid()) + ".xml");
  std::ofstream(discovery_profile_) << dds::discovery_server_profile(network);
  auto server = std::make_unique<ChildProcess>(
      *program, std::vector<std::string>{"-i", "0", "-x", discovery_profile_.string()});
  say("started the discovery server on %s:%d (pid %d)", network.discovery_server_address.c_str(),
      network.discovery_server_port, server->pid());
  return server;
}

void Launcher::stop_discovery_server(ChildProcess& server) {
  server.send_signal(SIGINT);
  const double deadline_s = now_s() + kStopGraceS;
  std::vector<std::string> lines;
  while (!server.poll_exit()) {
    server.read_output(lines);
    if (now_s() >= deadline_s) server.send_signal(SIGKILL);
    poll(nullptr, 0, 20);
  }
}

nlohmann::json Launcher::clean_shared_memory(const char* left_by, bool at_end) {
  const auto cleaning_started = std::chrono::steady_clock::now();
  const ShmCleanup cleaned = at_end ? clean_fastdds_shm_at_end() : clean_fastdds_shm();
  const nlohmann::json entry = {
      {"segments", cleaned.zombie_segments},
      {"ports", cleaned.zombie_ports},
      {"stray_files", cleaned.stray_files},
      {"in_use", cleaned.in_use},
      {"young", cleaned.young},
      {"wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - cleaning_started)
                     .count()},
      {"problem", cleaned.problem}};
  if (!cleaned.problem.empty()) {
    say("cannot clean /dev/shm of what %s left: %s", left_by, cleaned.problem.c_str());
  } else if (cleaned.zombie_segments + cleaned.zombie_ports + cleaned.stray_files > 0) {
    say("cleaned /dev/shm of %d shared-memory segment(s), %d port(s) and %d stray file(s) %s "
        "left",
        cleaned.zombie_segments, cleaned.zombie_ports, cleaned.stray_files, left_by);
  }
  return entry;
}

int Launcher::run() {
  dds::ShutdownSignal shutdown;
  const nlohmann::json shm_cleanup = clean_shared_memory("a killed run", false);
  const dds::Network network = graph_network(config_, kLauncherIdentity);
  // First, so that every client (this launcher's participant too) finds it.
  const std::unique_ptr<ChildProcess> discovery_server = start_discovery_server(network);
  // Closed before the run's last cleaning of /dev/shm, which its own
  // segment and ports (under dds.transport: shm) would otherwise be in.
  auto participant = std::make_unique<dds::Participant>(
      config_.dds.domain_id, kLauncherIdentity, partition_of(run_id_), false, launcher_network(network));
  // launch --set: the changes go out before this launcher is READY (so
  // before the clock starts), kept for the services that join (transient local).
  auto changes = participant->make_writer<msg::ParameterChangePubSubType>(topics::kParameterChange,
                                                                        dds::Channel::stream);
  std::uint64_t change_seq = 0;
  for (const LiveChange& c : changes_) {
    msg::ParameterChange change;
    change.header().seq(change_seq++);
    change.header().stamp_ns(core::to_ns(c.at_s));
    change.key(c.key);
    change.value(c.value);
    change.source(topics::kLaunchSetSource);
    changes.write(change);
    say("%s = %g from t=%.3f s", c.key.c_str(), c.value, c.at_s);
  }
  auto monitor = std::make_unique<Monitor>(*participant, shutdown, config_, name_);
  const double duration_s = config_.run.duration_s;
  char span[64] = "until Ctrl-C";
  if (duration_s > 0.0) std::snprintf(span, sizeof span, "for %.2f simulated s", duration_s);
  // Found by tools that join the newest run (ddsbot teleop without --run-id).
  const RunRegistration registration({run_id_, config_.dds.domain_id, config_.path});
  say("run %s: DDS domain %d, partition %s", run_id_.c_str(), config_.dds.domain_id,
      partition_of(run_id_).c_str());
  say("%s: %zu services, mode %s, %s", config_.path.c_str(), services_.size(),
      config::to_string(config_.mode), span);
  if (scheduling_.any()) say("scheduling: %s", scheduling_.describe().c_str());
  for (Service& service : services_) start(service);

  Outcome outcome = check_summary(*monitor, supervise(*monitor, shutdown));
  const int signal_number = shutdown.signal_number();
  if (signal_number != 0) say("%s: stopping every service", strsignal(signal_number));
  std::vector<ProcessMemory> memory;
  for (const Service& service : services_) {
    // At a tenth of the simulated time the run reached, whatever its length.
    const long early_rss_kib = service.rss.at(0.1 * service.rss.last_sim_s());
    memory.push_back(ProcessMemory{service.spec.name, service.memory.rss_kib, early_rss_kib,
                                   service.memory.peak_rss_kib});
  }
  // Before stopping them: a service's STOPPING would count as having been ready.
  const MonitorSnapshot before_stop = monitor->snapshot();
  const bool never_ready = !before_stop.ready_after_s && !before_stop.not_ready.empty() &&
                           now_s() >= config_.run.startup_timeout_s;
  if (stop_all(clock_here_ && outcome == Outcome::finished)) outcome = Outcome::failed;
  if (discovery_server) {
    stop_discovery_server(*discovery_server);
    std::error_code ignored;
    std::filesystem::remove(discovery_profile_, ignored);
  }
  port_tombstones_.release();
  shutdown.request();
  monitor->drain_now();
  const MonitorSnapshot snap = monitor->snapshot();
  std::string table;
  std::vector<std::string> non_finite;
  monitor->with_summary([&](RunSummary& summary) {
    summary.set_memory(memory);
    summary.set_restarts(restart_log_);
    table = summary.format();
    non_finite = summary.non_finite();
    report_ = summary.to_json();
  });
  monitor.reset();
  participant.reset();
  // Every process of the run is gone: what the killed ones left goes now,
  // not at the next launch.
  const nlohmann::json shm_cleanup_at_end = clean_shared_memory("this run's killed services", true);
  std::fputs(table.c_str(), stdout);
  for (const std::string& failure : snap.failures) say("reported failure: %s", failure.c_str());
  if (never_ready) {
    problem("never said READY: %s", join(before_stop.not_ready).c_str());
    if (before_stop.services_heard == 0 && !config_.dds.discovery_server.empty()) {
      // Nobody was heard at all: the participants never met. With a
      // discovery server, that is the server not running (or unreachable).
      problem(
          "no service was heard at all: is the discovery server %s running and reachable? "
          "(start it with `fastdds discovery -i 0 -l ADDRESS -p PORT` on its host, or set "
          "dds.start_discovery_server: true)",
          config_.dds.discovery_server.c_str());
    }
  }
  if (!non_finite.empty()) {
    problem("the summary holds values that are not finite: %s", join(non_finite).c_str());
    outcome = Outcome::failed;
  }
  const int code = outcome == Outcome::failed ? kExitServiceFailed
                   : signal_number != 0       ? 128 + signal_number
                                              : 0;
  report_["run_id"] = run_id_;
  report_["config"] = config_.path;
  report_["mode"] = config::to_string(config_.mode);
  report_["launcher"] = name_;
  report_["verdict"] = outcome == Outcome::failed ? "failed"
                       : signal_number != 0       ? "stopped"
                                                  : "complete";
  report_["exit_code"] = code;
  report_["failures"] = snap.failures;
  report_["problems"] = problems_;
  report_["never_ready"] = never_ready ? before_stop.not_ready : std::vector<std::string>{};
  report_["missed_ticks"] = snap.missed_states;
  report_["services"] = services_json();
  report_["shm_cleanup"] = shm_cleanup;
  report_["shm_cleanup_at_end"] = shm_cleanup_at_end;
  if (outcome == Outcome::failed) {
    say("run failed");
  } else if (signal_number == 0) {
    say("run complete");
  }
  return code;
}

}  // namespace ddsbot::launcher
