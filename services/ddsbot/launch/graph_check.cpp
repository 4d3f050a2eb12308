#include "launch/graph_check.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_config/live_tunable.hpp"
#include "ddsbot_config/config_loader.hpp"
#include "ddsbot_config/effective_config.hpp"
#include "ddsbot_config/tables.hpp"
#include "ddsbot_dds/network.hpp"
#include "ddsbot_node/graph_network.hpp"
#include "ddsbot_node/pty_link.hpp"
#include "ddsbot_node/service_main.hpp"
#include "ddsbot_node/service_roster.hpp"
#include "ddsbot_recording_files/recording_folder.hpp"
#include "launch/child_process.hpp"

namespace ddsbot::launcher {

namespace {

const char* const kSimulatedUnoProgram = "ddsbot-simavr";

config::ConfigError error_at(const config::Config& config, const config::ServiceSpec& spec,
                             std::size_t index, const std::string& key, const std::string& what) {
  return config::ConfigError{spec.file.empty() ? config.path : spec.file, spec.line, spec.column,
                             "services[" + std::to_string(index) + "]." + key, what};
}

// The folder exists (or is made) and a file can be created in it.
std::string check_trace_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return "cannot create folder '" + dir + "': " + ec.message();
  if (!fs::is_directory(dir, ec)) return "'" + dir + "' is not a folder";
  if (access(dir.c_str(), W_OK) != 0) {
    return "cannot write into folder '" + dir + "': " + std::strerror(errno);
  }
  return "";
}

// --out DIR: the recorder joins the graph like any service, not a clock and
// never restarted (a restart would start an empty recording).
void add_recorder(config::Config& config, const GraphRequest& request) {
  const std::string& out_dir = *request.out_dir;
  std::string problem = claimed_elsewhere(recording::kFolderClaim, out_dir)
                            ? "another recorder is recording into " + out_dir
                            : recording::check_out_folder(out_dir, "", request.force);
  if (problem.empty()) problem = check_trace_dir(out_dir);
  if (!problem.empty()) throw std::invalid_argument("--out: " + problem);
  for (const config::ServiceSpec& spec : config.services) {
    if (spec.name == kRecorderService) {
      throw std::invalid_argument("--out: the config already has a service named '" + spec.name +
                                  "' (" + spec.file + ":" + std::to_string(spec.line) +
                                  "); give it --out in its args instead");
    }
  }
  config::ServiceSpec recorder;
  recorder.name = kRecorderService;
  recorder.executable = kRecorderProgram;
  recorder.args = {"--out", std::filesystem::absolute(out_dir).lexically_normal().string()};
  if (request.force) recorder.args.push_back("--force");
  if (request.lossless) recorder.args.push_back("--lossless");
  recorder.restart = config::RestartPolicy::never;
  if (request.host) recorder.host = *request.host;  // it records where it was asked for
  config.services.push_back(recorder);
}

// A service launch adds (--live, --ros2), unless the config lists its
// program already; never the clock.
void add_service(config::Config& config, const GraphRequest& request, const char* name,
                 const char* program, config::RestartPolicy restart) {
  for (const config::ServiceSpec& spec : config.services) {
    if (spec.executable == program) return;
  }
  config::ServiceSpec spec;
  spec.name = name;
  spec.executable = program;
  spec.restart = restart;
  if (restart == config::RestartPolicy::on_failure) {
    spec.max_restarts = 3;
    spec.backoff_s = 0.5;
  }
  if (request.host) spec.host = *request.host;
  config.services.push_back(spec);
}

// "KEY=VALUE@T": checked as `ddsbot set` checks it.
LiveChange parse_live_change(const std::string& text) {
  const std::size_t eq = text.find('=');
  const std::size_t at = text.rfind('@');
  if (eq == std::string::npos || at == std::string::npos || at < eq) {
    throw std::invalid_argument("--set " + text + ": expected KEY=VALUE@T, e.g. controller.kp_v_s_per_rad=3@10");
  }
  LiveChange change;
  change.key = text.substr(0, eq);
  const std::string problem = config::check_live_value(change.key, text.substr(eq + 1, at - eq - 1), change.value);
  if (!problem.empty()) throw std::invalid_argument("--set: " + problem);
  char* end = nullptr;
  const std::string when = text.substr(at + 1);
  change.at_s = std::strtod(when.c_str(), &end);
  if (when.empty() || *end != '\0' || !(change.at_s >= 0)) {
    throw std::invalid_argument("--set " + text + ": the time after @ must be a run time in s, >= 0");
  }
  return change;
}

}  // namespace

std::string launcher_name(const std::optional<std::string>& host,
                          const std::vector<std::string>& only) {
  if (host) return "launcher@" + *host;
  return only.empty() ? "launcher" : "launcher[" + join(only, ",") + "]";
}

std::string parse_declared_number(const std::string& option, const std::string& text,
                                  const config::ParamDoc& declared, double& out) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value)) {
    return option + ": expected a finite number (" + declared.unit + "), got '" + text + "'";
  }
  if (!declared.bounds->contains(value)) {
    return option + ": " + declared.bounds->describe() + " " + declared.unit + ", like " +
           declared.path + " (got " + text + ")";
  }
  out = value;
  return "";
}

PreparedGraph prepare_graph(const GraphRequest& request) {
  PreparedGraph graph;
  graph.config =
      config::load_effective_config(request.config_path, request.mode, request.domain_id);
  config::Config& config = graph.config;
  if (request.duration) {
    config::ParamDoc declared = config::run_table().doc("duration_s");
    declared.path = "run.duration_s";
    const std::string problem =
        parse_declared_number("--duration", *request.duration, declared, config.run.duration_s);
    if (!problem.empty()) throw std::invalid_argument(problem);
  }
  if (request.trace_dir) config.run.trace_dir = *request.trace_dir;
  if (request.out_dir) add_recorder(config, request);
  for (const std::string& text : request.changes) graph.changes.push_back(parse_live_change(text));
  if (request.allow_drive) config.bridge.allow_drive = true;
  // The bridge is never restarted: its clients would lose their session
  // anyway. ddsbot-ros2 is, as ROS 2 tools find it again by themselves.
  if (request.live || request.allow_drive) {
    add_service(config, request, kBridgeService, kBridgeProgram, config::RestartPolicy::never);
  }
  if (request.ros2) {
    add_service(config, request, kRos2Service, kRos2Program, config::RestartPolicy::on_failure);
  }

  std::vector<config::ConfigError> errors;
  graph.host = request.host;
  for (const config::ServiceSpec& spec : config.services) {
    if (!config::runs_in_mode(spec, config.mode) || spec.host.empty()) continue;
    if (std::find(graph.hosts.begin(), graph.hosts.end(), spec.host) == graph.hosts.end()) {
      graph.hosts.push_back(spec.host);
    }
  }
  if (request.host &&
      std::find(graph.hosts.begin(), graph.hosts.end(), *request.host) == graph.hosts.end()) {
    throw std::invalid_argument(
        "--host " + *request.host + ": no service of mode " + config::to_string(config.mode) +
        " has `host: " + *request.host +
        "` (hosts in the config: " + (graph.hosts.empty() ? "none" : join(graph.hosts)) + ")");
  }
  const std::vector<std::string> known = active_services(config);
  for (const std::string& name : request.only) {
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      throw std::invalid_argument("--only " + name + ": no service of mode " +
                                  config::to_string(config.mode) + " is named '" + name +
                                  "' (services: " + join(known) + ")");
    }
  }
  const auto chosen = [&](const std::string& name) {
    // --out's recorder records where it was asked for.
    return request.only.empty() || (request.out_dir && name == kRecorderService) ||
           ((request.live || request.allow_drive) && name == kBridgeService) ||
           (request.ros2 && name == kRos2Service) ||
           std::find(request.only.begin(), request.only.end(), name) != request.only.end();
  };
  graph.launcher = launcher_name(request.host, request.only);
  // With --host, every machine's launcher; otherwise this one only.
  if (request.host) {
    for (const std::string& h : graph.hosts) graph.clock_waits_for.push_back(launcher_name(h));
  } else {
    graph.clock_waits_for = {graph.launcher};
  }
  for (std::size_t i = 0; i < config.services.size(); ++i) {
    const config::ServiceSpec& spec = config.services[i];
    if (!config::runs_in_mode(spec, config.mode)) continue;
    if (request.host && spec.host != *request.host) continue;
    if (!chosen(spec.name)) continue;
    const std::optional<std::string> path = find_executable(spec.executable);
    if (!path) {
      errors.push_back(error_at(config, spec, i, "executable",
                                "program '" + spec.executable +
                                    "' not found next to the launcher or on PATH (mode " +
                                    config::to_string(config.mode) + ")"));
      continue;
    }
    graph.services.push_back(PreparedService{spec, *path});
    if (spec.executable == kSimulatedUnoProgram && config.hardware) {
      // The simulated Uno links its port at hardware.port: refused now if
      // something of the user's is there, not once half the graph runs.
      const std::string& port = config.hardware->port;
      const PtyLinkCheck there = check_pty_link(port);
      std::string problem = there.state == PtyLinkState::not_a_link ? there.why : "";
      if (problem.empty() && claimed_elsewhere(kPortClaim, port)) {
        problem = "another simulated Uno (ddsbot-simavr) runs on it";
      }
      if (!problem.empty()) {
        errors.push_back(config::ConfigError{config.robot_place.file, config.robot_place.line,
                                             config.robot_place.column, "hardware.port",
                                             "the simulated Uno (services[" + std::to_string(i) +
                                                 "]) links its serial port at " + port + ", but " +
                                                 problem + "; give it a path of its own"});
      }
    }
  }
  if (!config.run.trace_dir.empty()) {
    const std::string problem = check_trace_dir(config.run.trace_dir);
    if (!problem.empty()) {
      errors.push_back(config::ConfigError{request.trace_dir ? "--trace-dir" : config.path, 0, 0,
                                           request.trace_dir ? "" : "run.trace_dir", problem});
    }
  }
  try {
    if (!request.check_keys) config.dds.security.keys.clear();
    graph_network(config, kLauncherIdentity);
    for (const PreparedService& service : graph.services) graph_network(config, service.spec.name);
  } catch (const std::invalid_argument& e) {
    errors.push_back(config::ConfigError{config.path, 0, 0, "", e.what()});
  }
  if (!errors.empty()) throw config::ConfigErrors(std::move(errors));
  return graph;
}

}  // namespace ddsbot::launcher
