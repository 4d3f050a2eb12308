// Which services of the config take part in this mode, and which of them have
// said READY (or later) on the status topic.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "ddsbot_config/config.hpp"
#include "ddsbot_core/side.hpp"
#include "ddsbot_core/text.hpp"
#include "msg/Status.h"

namespace ddsbot {

// Names of the services that run in the config's mode, in config order.
std::vector<std::string> active_services(const config::Config& config);

// The recorder's program, and the name `launch --out` gives its recorder.
inline constexpr const char* kRecorderProgram = "ddsbot-recorder";
inline constexpr const char* kRecorderService = "recorder";
inline constexpr const char* kBridgeProgram = "ddsbot-foxglove-bridge";
inline constexpr const char* kBridgeService = "bridge";
inline constexpr const char* kRos2Program = "ddsbot-ros2";
inline constexpr const char* kRos2Service = "ros2";
// The participants of a run that are no service of it: their DDS names, and
// their identities in a keystore (dds.security.keys).
inline constexpr const char* kLauncherIdentity = "launcher";
inline constexpr const char* kSetIdentity = "ddsbot-set";
// The wheel controller's program and its option naming the wheel.
inline constexpr const char* kWheelControllerProgram = "ddsbot-wheel-controller";
inline constexpr const char* kReplayProgram = "ddsbot-replay";
// The services of the config's mode that are the graph's own writers of a
// wheel's commands: its controller (`--wheel SIDE`), and a replay, which
// plays recorded commands back. Nothing else may write them (WriterWatch).
std::set<std::string> wheel_command_writers(const config::Config& config, core::Side side);
inline constexpr const char* kOdometryProgram = "ddsbot-odometry";
// Whether a service of the config's mode runs `program` (kRecorderProgram ...).
bool runs_program(const config::Config& config, const char* program);
// Whether the graph has a recorder in its mode (a lockstep clock waits for it).
bool has_recorder(const config::Config& config);
// Which batches the graph's services send their per-tick samples again in,
// for a reader of the whole graph: every sample on ddsbot/recorder/batch for
// its recorder, a few a second of each writer on ddsbot/live/batch for its
// Foxglove bridge (SampleBatcher). Lockstep only: there a datagram per
// sample to the recorder halved the run's speed. Not with DDS Security: a
// batch names the topics of its samples, and the recorder could not hold
// each service to the topics its grant allows. Not without a reader: each
// sample would be serialized a second time, every tick, for nobody.
struct GraphBatches {
  bool for_recorder = false;
  bool for_live_view = false;
};
GraphBatches graph_batches(const config::Config& config);

class ServiceRoster {
 public:
  explicit ServiceRoster(std::vector<std::string> expected) : expected_(std::move(expected)) {}

  void on_status(const msg::ServiceStatus& status) {
    heard_.insert(status.service());
    if (status.state() != msg::SERVICE_STARTING) {
      ready_.insert(status.service());
    } else if (!status.detail().empty()) {
      waiting_for_[status.service()] = status.detail();
    }
  }
  std::vector<std::string> missing() const {
    std::vector<std::string> names;
    for (const std::string& name : expected_) {
      if (ready_.count(name) == 0) names.push_back(name);
    }
    return names;
  }
  // The same, each with what it said it waits for: "gateway (cannot open ...)".
  std::vector<std::string> missing_described() const {
    std::vector<std::string> out = missing();
    for (std::string& name : out) {
      const auto found = waiting_for_.find(name);
      if (found != waiting_for_.end()) name += " (" + found->second + ")";
    }
    return out;
  }
  bool all_ready() const { return missing().empty(); }
  // Services whose status came at all (any state): none means the graph's
  // participants never found each other (discovery).
  std::size_t heard() const {
    std::size_t n = 0;
    for (const std::string& name : expected_) n += heard_.count(name);
    return n;
  }

 private:
  std::vector<std::string> expected_;
  std::set<std::string> ready_;
  std::set<std::string> heard_;
  std::map<std::string, std::string> waiting_for_;  // the latest STARTING detail
};

// Names joined for messages (one join for the project: core::join).
using core::join;

}  // namespace ddsbot
