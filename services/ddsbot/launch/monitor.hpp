// The launcher's window on the graph: a thread that listens to status, the
// clock's ticks (in batches, off the critical path), the estimator's newest
// odometry (its monitor topic, once per batch of ticks it integrated) and, on
// hardware, ground truth, and feeds the run summary. It also keeps
// the graph's last odometry estimate, for a restarted estimator to resume from.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <thread>

#include "ddsbot_config/config.hpp"
#include "ddsbot_node/service_roster.hpp"
#include "ddsbot_node/status_reporter.hpp"
#include "ddsbot_dds/participant.hpp"
#include "ddsbot_dds/waiter.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/LinkPubSubTypes.h"
#include "msg/MonitorPubSubTypes.h"
#include "msg/StatusPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"
#include "launch/run_summary.hpp"

namespace ddsbot::launcher {

struct MonitorSnapshot {
  std::optional<double> ready_after_s;          // since the monitor started
  std::vector<std::string> not_ready;           // services not READY yet, and why
  std::optional<double> first_step_after_s;     // until tick 1: every endpoint matched
  std::optional<std::uint64_t> last_state_seq;  // newest tick seen (both wheels')
  std::optional<std::uint64_t> last_odometry_seq;
  std::uint64_t missed_states = 0;    // ticks never received (gaps in seq)
  double sim_s = 0.0;                 // stamp of the newest state
  double wall_s = 0.0;                // from the first state to the newest
  std::vector<std::string> failures;  // FAILED statuses, "service: detail"
  bool clock_finished = false;        // the graph's clock said FINISHED
  std::size_t services_heard = 0;     // services whose status came, in any state
};

class Monitor {
 public:
  Monitor(dds::Participant& participant, dds::ShutdownSignal& shutdown,
          const config::Config& config, const std::string& name = "launcher");
  ~Monitor();

  MonitorSnapshot snapshot() const;
  // Readable (an eventfd) once the clock has said FINISHED or a service
  // FAILED, so that the launcher's loop, asleep on its children, learns at
  // once; read it to clear.
  int news_fd() const { return news_fd_; }
  // Takes what has arrived now: after a signal the monitor's own thread has
  // stopped, and the services' last words (the gateway's final link health,
  // a FAILED) come while they stop.
  void drain_now() { drain(); }
  // Waits (bounded) until both wheels' tick `seq`, and its odometry if there
  // is any, were seen.
  bool wait_for_tick(std::uint64_t seq, std::chrono::milliseconds timeout) const;
  // Offers the newest odometry estimate on the resume topic, for a service
  // about to be restarted; false if there is none yet.
  bool offer_resume();
  template <typename F>
  void with_summary(F&& f) {
    std::lock_guard<std::mutex> lock(mutex_);
    f(summary_);
  }

 private:
  using Clock = std::chrono::steady_clock;
  void loop();
  void report_ready_once_heard();
  void drain();
  void drain_ticks(Clock::time_point now);
  void on_tick(const msg::TickDigest& tick);

  dds::Reader<msg::ServiceStatusPubSubType> status_reader_;
  dds::Reader<msg::TickDigestBatchPubSubType> tick_reader_;
  dds::Reader<msg::OdometryEstimatePubSubType> odometry_reader_;
  // Simulated, the plant's ticks carry the truth; on hardware the simulated
  // Uno (if any) publishes it on its topic.
  dds::Reader<msg::Pose2DPubSubType> truth_reader_;
  dds::Reader<msg::LinkHealthPubSubType> health_reader_;
  dds::Writer<msg::OdometryEstimatePubSubType> resume_writer_;
  dds::Waiter waiter_;
  StatusReporter status_;
  ServiceRoster roster_;
  std::string clock_name_;
  Clock::time_point started_ = Clock::now();
  // READY waits for odometry's writer (the graph has odometry) until then.
  bool awaits_odometry_ = false;
  bool reported_ready_ = false;
  Clock::time_point ready_at_latest_;
  std::optional<std::int64_t> first_written_ns_;
  std::int64_t last_written_ns_ = 0;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  RunSummary summary_;
  MonitorSnapshot snapshot_;
  std::optional<msg::OdometryEstimate> last_odometry_;
  int news_fd_ = -1;
  std::thread thread_;
};

}  // namespace ddsbot::launcher
