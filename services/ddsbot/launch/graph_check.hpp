// What `ddsbot check` and `ddsbot launch` both do before anything starts, so
// that they can never disagree: load and validate the config in its effective
// mode, find every service's program, and make sure the trace folder is
// usable. Every problem is a ConfigError, reported with exit code 2.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ddsbot_config/config.hpp"
#include "ddsbot_config/param.hpp"

namespace ddsbot::launcher {

struct GraphRequest {
  std::string config_path;
  std::optional<std::string> mode;       // --mode
  std::optional<int> domain_id;          // --domain
  std::optional<std::string> duration;   // --duration, as typed
  std::optional<std::string> trace_dir;  // --trace-dir
  std::optional<std::string> out_dir;    // --out: add a recorder writing there
  bool live = false;                     // --live: add the Foxglove bridge
  bool allow_drive = false;              // --allow-drive: bridge.allow_drive: true
  bool ros2 = false;                     // --ros2: add ddsbot-ros2
  bool check_keys = true;                // with dds.security.keys: every identity's files
  std::vector<std::string> changes;      // --set KEY=VALUE@T, as typed
  bool force = false;                    // --force: it may replace a recording there
  bool lossless = false;                 // --lossless: a lost state fails the run
  std::optional<std::string> host;       // --host: only the services of this machine
  std::vector<std::string> only;         // --only: only these services (by name)
};

struct PreparedService {
  config::ServiceSpec spec;
  std::string executable;  // absolute path
};

// A live-tunable key changed at a run time (launch --set), sent before the clock starts.
struct LiveChange {
  std::string key;
  double value = 0;
  double at_s = 0;
};

struct PreparedGraph {
  std::vector<LiveChange> changes;
  config::Config config;                     // effective: overrides applied
  std::vector<PreparedService> services;     // this launcher's: of the mode (and --host), in order
  std::optional<std::string> host;           // --host: the graph spans machines
  std::vector<std::string> hosts;            // then every host label of the mode, for the clock
  std::string launcher;                      // this launcher's name in the run's status
  std::vector<std::string> clock_waits_for;  // the launchers the clock waits for
};

// The launcher's name in the run's status: "launcher"; "launcher@HOST" for
// one of several machines' launchers; "launcher[a,b]" for one started with
// --only a,b.
std::string launcher_name(const std::optional<std::string>& host,
                          const std::vector<std::string>& only = {});

// Throws config::ConfigErrors (all problems at once) or std::invalid_argument.
PreparedGraph prepare_graph(const GraphRequest& request);

// A number typed on the command line for a declared parameter: checked
// against that declaration's range. "" if fine (and `out` set), else why not.
std::string parse_declared_number(const std::string& option, const std::string& text,
                                  const config::ParamDoc& declared, double& out);

}  // namespace ddsbot::launcher
