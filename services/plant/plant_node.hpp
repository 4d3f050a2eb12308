// The simulated hardware: publishes what the serial gateway would (wheel
// states) and applies what it would read (wheel commands), plus ground truth.
// Two clocks: lockstep (step as soon as every wheel has answered) and
// realtime (one tick per sample period of wall time, on a cyclic schedule).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ddsbot_config/config.hpp"
#include "ddsbot_node/csv_trace.hpp"
#include "ddsbot_node/log.hpp"
#include "ddsbot_node/node.hpp"
#include "ddsbot_node/command_guard.hpp"
#include "ddsbot_node/node_io.hpp"
#include "ddsbot_node/tick_digest.hpp"
#include "ddsbot_core/cyclic_clock.hpp"
#include "ddsbot_core/diff_drive_plant.hpp"
#include "ddsbot_core/lockstep_barrier.hpp"
#include "ddsbot_core/progress_timeout.hpp"
#include "latency_recorder.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/RecorderPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"

namespace ddsbot::plant {

// What the plant service needs, and nothing more.
struct PlantParams {
  core::RobotParams robot;
  config::PlantSection plant;
  std::optional<std::uint64_t> last_tick;  // as the clock, the run ends here
  bool wait_for_recorder = false;          // lockstep: the graph has a recorder
  // The graph's own writers of each wheel's commands (wheel_command_writers);
  // empty: not guarded.
  core::PerWheel<std::set<std::string>> command_writers;
};

// Lockstep: how far the clock may run ahead of the recorder's progress. In
// lockstep the per-tick samples reach the recorder in batches, whose
// writers keep their last dds::kBatchDepth batches for a repair: the
// plant's, 85 ticks a batch (SampleBatcher: 256 samples, three a tick), the
// others' more. So the recorder misses nothing while it is fewer than
// 8 x 85 ticks behind; 150 leaves the clock room for a full batch of its
// own in flight plus the progress's cadence (recorder::kProgressEveryTicks)
// before it waits, and it sends its batch on at once when it does.
inline constexpr std::uint64_t kRecorderWindowTicks = 150;

PlantParams plant_params(const config::Config& config, const ServiceContext& context);

class PlantNode final : public Node {
 public:
  PlantNode(const PlantParams& params, NodeIo& io);

  Verdict start(Clock::time_point now) override;
  Verdict react(Clock::time_point now) override;
  std::optional<Clock::time_point> deadline() const override;
  void finish() override;
  std::vector<std::string> report() const override;

 private:
  Verdict react_lockstep(Clock::time_point now);
  Verdict react_realtime(Clock::time_point now);
  void publish_tick(Clock::time_point now);
  void write_states();
  void resend_unanswered(Clock::time_point now);
  std::int64_t resend_after_ns() const;
  void drain_commands(Clock::time_point now);
  void step(const core::PerWheel<double>& requested_v);
  bool at_end() const { return params_.last_tick && plant_.tick() >= *params_.last_tick; }
  // Lockstep with a recorder: stepping to the next tick keeps it within the window.
  bool recorder_keeps_up() const;
  void drain_progress();
  std::string missing_wheels() const;
  std::string recorded_text() const;

  PlantParams params_;
  bool lockstep_;
  core::DiffDrivePlant plant_;
  core::LockstepBarrier barrier_;
  core::ProgressTimeout stall_;  // lockstep: the wait for this tick's answers
  bool told_slow_ = false;
  // Lockstep: when this tick's states go out again if still unanswered.
  std::int64_t resend_at_ns_ = 0;
  std::uint64_t resends_ = 0;
  log::Throttle resend_log_;
  // plant.faults.lose_samples_every_ticks: this tick's first states were "lost",
  // and so is the first answer from each wheel.
  core::PerWheel<bool> lose_answer_;
  core::CommandHold hold_;
  core::CyclicClock clock_;  // realtime
  LatencyRecorder latency_;
  // Lockstep: wall time from one tick's states to the next's, the cost of a
  // tick that `ddsbot bench` compares with a DDS round trip.
  core::LatencyHistogram tick_interval_;
  std::optional<Clock::time_point> last_publish_;
  core::PerWheel<double> last_requested_v_;
  core::PerWheel<Output<msg::WheelStatePubSubType>> state_writers_;
  core::PerWheel<Input<msg::WheelCommandPubSubType>> command_readers_;
  Output<msg::Pose2DPubSubType> truth_writer_;
  Input<msg::RecorderProgressPubSubType> progress_reader_;
  std::optional<std::uint64_t> recorded_through_;
  TickDigestWriter digest_;
  SampleBatcher* batcher_ = nullptr;  // the recorder's batches, in a lockstep graph
  CsvTrace trace_;
  log::Throttle stale_log_;
};

}  // namespace ddsbot::plant
