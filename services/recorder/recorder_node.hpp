// The recorder service: takes every sample of the run's topics, and writes
// the recording when the run ends, however it ends (finished, Ctrl-C,
// SIGTERM): DIR/recording.tsv, DIR/recording.mat, DIR/config.yaml (the
// effective config, so the figures know the robot and the gains) and
// DIR/recording_summary.yaml (rows and losses, for the launcher's summary).
// It reads topics only, never another service's traces. It writes nothing
// where no sample came, and refuses a folder that holds another run's
// recording unless told to replace it.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ddsbot_node/log.hpp"
#include "ddsbot_node/node.hpp"
#include "ddsbot_node/node_io.hpp"
#include "ddsbot_node/path_claim.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/LinkPubSubTypes.h"
#include "msg/RecorderPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"
#include "run_recorder.hpp"

namespace ddsbot::recorder {

struct RecorderParams {
  std::string out_dir;
  RecorderSettings settings;
  std::string effective_config;  // YAML
  std::string run_id;            // "" outside a launched run
  bool force = false;            // replace another run's recording in out_dir
  bool lossless = false;         // a lost sample fails the run
};

// Progress goes out every this many ticks: a lockstep clock lets the
// recorder fall kRecorderWindowTicks behind (plant_node), well within it.
inline constexpr std::uint64_t kProgressEveryTicks = 16;

class RecorderNode final : public Node {
 public:
  RecorderNode(RecorderParams params, NodeIo& io);

  Verdict react(Clock::time_point now) override;
  // Ten topics, none of whose writers waits for it: batched, off the receive thread.
  Wake wake() const override { return Wake::batched; }
  void finish() override;
  void shutdown() override;
  std::string status_detail() const override;
  std::vector<std::string> report() const override;

 private:
  void claim_folder();
  void drain();
  void on_arrival(core::Side side, SequenceTracker::Arrival arrival,
                  const SequenceTracker& sequence);
  void publish_progress(bool always);
  void write_files();

  RecorderParams params_;
  std::unique_ptr<PathClaim> claim_;  // the folder, held while recording
  NodeIo& io_;
  RunRecorder recorder_;
  core::PerWheel<Input<msg::WheelStatePubSubType>> states_;
  core::PerWheel<Input<msg::WheelCommandPubSubType>> commands_;
  core::PerWheel<Input<msg::WheelSetpointPubSubType>> setpoints_;
  Input<msg::BodyCommandPubSubType> body_;
  Input<msg::OdometryEstimatePubSubType> odometry_;
  Input<msg::Pose2DPubSubType> truth_;
  Input<msg::LinkHealthPubSubType> health_;
  Output<msg::RecorderProgressPubSubType> progress_;
  std::optional<std::uint64_t> progress_sent_;
  std::uint64_t progress_count_ = 0;
  log::Throttle loss_log_;
  std::size_t lost_said_ = 0;
  bool written_ = false;
};

}  // namespace ddsbot::recorder
