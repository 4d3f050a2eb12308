// One service's life: STARTING -> READY -> RUNNING -> FINISHED or FAILED (or
// STOPPING on a signal), with the heartbeat and the wait loop. It drives a
// Node, which only reacts to its inputs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ddsbot_config/config.hpp"
#include "ddsbot_dds/participant.hpp"
#include "ddsbot_dds/shutdown_signal.hpp"
#include "ddsbot_dds/waiter.hpp"
#include "ddsbot_node/exit_codes.hpp"
#include "ddsbot_node/node.hpp"
#include "ddsbot_node/node_io.hpp"
#include "ddsbot_node/reactor.hpp"
#include "ddsbot_node/status_reporter.hpp"

namespace ddsbot {

class Lifecycle {
 public:
  Lifecycle(const config::Config& config, dds::Participant& participant,
            dds::ShutdownSignal& shutdown, dds::Waiter& waiter, Reactor& reactor,
            StatusReporter& status, const NodeIo& io, std::vector<std::string> wait_for);

  // Runs the node to its end; returns the process exit code: 0 finished,
  // 3 failed, 128+N stopped by signal N (0 if stopped from inside).
  int run(Node& node);
  // For a node that could not even be built: exits `code`.
  int fail(const std::string& why, int code = kExitRuntimeError);

 private:
  using Clock = Node::Clock;
  // What ended a wait: time or input (ok), a signal, or a second writer of
  // one of our exclusive topics.
  enum class Wait { ok, stopped, conflict };

  // `failure` says why, when --ready-timeout passed first.
  Wait until_ready(Node& node, std::string& failure);
  // The clock starts only once every other service is READY, so no tick
  // escapes anyone.
  Wait wait_for_graph(std::string& failure);
  Wait wait_until(std::optional<Clock::time_point> deadline);
  // A node's react_interval(): until then only its own conditions wake it.
  Wait rest_until(Clock::time_point until);
  int end(Node& node, const Verdict& verdict);
  int stopped(Node& node);
  void linger_for_conflict();
  // What the recorder's batches hold goes before the participant does.
  void flush_batches();
  static constexpr std::chrono::seconds kConflictLinger{2};
  void log_report(const Node& node) const;
  void report_detail(const Node& node);
  void report_detail(std::string detail);
  void report_progress(const Node& node);  // RUNNING once active, and the detail
  // One reaction and its reports, in whichever thread the reactor runs it.
  Verdict step(Node& node);

  const config::Config& config_;
  dds::Participant& participant_;
  dds::ShutdownSignal& shutdown_;
  dds::Waiter& waiter_;
  Reactor& reactor_;
  StatusReporter& status_;
  const NodeIo& io_;
  std::vector<std::string> wait_for_;
  std::string detail_;    // the node's status detail last reported
  bool running_ = false;  // RUNNING reported
  // The node's deadline this thread last went to sleep for (under the reactor's lock).
  std::optional<Clock::time_point> sleeping_until_;
};

}  // namespace ddsbot
