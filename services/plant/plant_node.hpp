// The simulated hardware: publishes what the serial gateway would (wheel
// states) and applies what it would read (wheel commands), plus ground truth.
// Two clocks: lockstep (step as soon as every wheel has answered) and realtime
// (a 10 ms wall-clock tick).
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "ddsbot_common/csv_trace.hpp"
#include "ddsbot_common/status_reporter.hpp"
#include "ddsbot_core/diff_drive_plant.hpp"
#include "ddsbot_core/lockstep_barrier.hpp"
#include "ddsbot_dds/participant.hpp"
#include "ddsbot_dds/waiter.hpp"
#include "latency_recorder.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/StatusPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"

namespace ddsbot::plant {

struct PlantRunOptions {
  std::optional<double> until_s;      // stop after this much simulated time
  std::string trace_path;             // "" for no trace
  std::vector<std::string> wait_for;  // more services to hear READY from, e.g. "launcher"
};

class PlantNode {
 public:
  PlantNode(const config::Config& config, const std::string& name, dds::Participant& participant,
            dds::ShutdownSignal& shutdown, const PlantRunOptions& options);

  // Returns the process exit code.
  int run();

 private:
  using Clock = std::chrono::steady_clock;

  bool wait_for_services();
  int run_lockstep();
  int run_realtime();
  void publish_tick();
  void drain_commands();
  void step(const core::PerWheel<double>& requested_v);
  bool finished() const;
  std::string missing_wheels() const;
  int finish();
  int fail(const std::string& why);

  const config::Config& config_;
  std::string name_;
  dds::ShutdownSignal& shutdown_;
  PlantRunOptions options_;
  core::DiffDrivePlant plant_;
  core::LockstepBarrier barrier_;
  core::CommandHold hold_;
  LatencyRecorder latency_;
  core::PerWheel<double> last_requested_v_;
  core::PerWheel<dds::Writer<msg::WheelStatePubSubType>> state_writers_;
  core::PerWheel<dds::Reader<msg::WheelCommandPubSubType>> command_readers_;
  dds::Writer<msg::Pose2DPubSubType> truth_writer_;
  dds::Reader<msg::ServiceStatusPubSubType> status_reader_;
  StatusReporter status_;
  dds::Waiter waiter_;
  CsvTrace trace_;
};

}  // namespace ddsbot::plant
