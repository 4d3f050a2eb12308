// The odometry estimator: pairs the wheels' states by sequence number and
// integrates the pose.
#pragma once

#include <optional>
#include <string>

#include "config/config.hpp"
#include "ddsbot_common/csv_trace.hpp"
#include "ddsbot_common/status_reporter.hpp"
#include "ddsbot_core/odometry.hpp"
#include "ddsbot_core/seq_pairer.hpp"
#include "ddsbot_dds/participant.hpp"
#include "ddsbot_dds/waiter.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"

namespace ddsbot::odometry {

class OdometryNode {
 public:
  OdometryNode(const config::Config& config, const std::string& name, dds::Participant& participant,
               dds::ShutdownSignal& shutdown, const std::string& trace_path);
  int run();

 private:
  struct Counts {
    std::int64_t counts;
    std::int64_t stamp_ns;
  };
  void process_pairs();

  core::Odometry odometry_;
  core::SeqPairer<Counts> pairer_;
  std::optional<std::int64_t> last_stamp_ns_;
  core::PerWheel<dds::Reader<msg::WheelStatePubSubType>> state_readers_;
  dds::Writer<msg::Pose2DPubSubType> odometry_writer_;
  StatusReporter status_;
  dds::Waiter waiter_;
  CsvTrace trace_;
  bool running_reported_ = false;
};

}  // namespace ddsbot::odometry
