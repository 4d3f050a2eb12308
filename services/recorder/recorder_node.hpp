// The recorder service: takes every sample of the run's topics, and writes
// the recording when the run ends, however it ends (finished, Ctrl-C,
// SIGTERM): DIR/recording.tsv, DIR/recording.mat, DIR/config.yaml (the
// effective config, so the figures know the robot and the gains) and
// DIR/recording_summary.yaml (rows and losses, for the launcher's summary).
// It reads topics only, never another service's traces.
#pragma once

#include <string>
#include <vector>

#include "ddsbot_common/node.hpp"
#include "ddsbot_common/node_io.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"
#include "run_recorder.hpp"

namespace ddsbot::recorder {

struct RecorderParams {
  std::string out_dir;
  ReferenceSettings references;
  std::string effective_config;  // YAML
};

class RecorderNode final : public Node {
 public:
  RecorderNode(RecorderParams params, NodeIo& io);

  Verdict react(Clock::time_point now) override;
  // Nine topics, none of whose writers waits for it: batched, off the receive thread.
  Wake wake() const override { return Wake::batched; }
  void finish() override;
  void shutdown() override;
  std::string status_detail() const override;
  std::vector<std::string> report() const override;

 private:
  void drain();
  void write_files();

  RecorderParams params_;
  NodeIo& io_;
  RunRecorder recorder_;
  core::PerWheel<dds::Reader<msg::WheelStatePubSubType>> states_;
  core::PerWheel<dds::Reader<msg::WheelCommandPubSubType>> commands_;
  core::PerWheel<dds::Reader<msg::WheelSetpointPubSubType>> setpoints_;
  dds::Reader<msg::BodyCommandPubSubType> body_;
  dds::Reader<msg::OdometryEstimatePubSubType> odometry_;
  dds::Reader<msg::Pose2DPubSubType> truth_;
  bool written_ = false;
  std::vector<std::string> written_files_;
};

}  // namespace ddsbot::recorder
