// The odometry estimator: pairs the wheels' counts by sequence number (from
// their states, or in lockstep from the clock's tick digests) and integrates
// the pose. A restarted estimator first takes its predecessor's
// last estimate (pose and the counts it came from) from the launcher, and
// continues from there rather than from pose 0. The launcher follows the
// estimator on the monitor topic: the newest estimate once per react.
#pragma once

#include <optional>
#include <string>

#include "ddsbot_config/config.hpp"
#include "ddsbot_node/csv_trace.hpp"
#include "ddsbot_node/log.hpp"
#include "ddsbot_node/node.hpp"
#include "ddsbot_node/node_io.hpp"
#include "ddsbot_core/odometry.hpp"
#include "ddsbot_core/seq_pairer.hpp"
#include "ddsbot_core/stamp.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/MonitorPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"

namespace ddsbot::odometry {

// What the odometry service needs, and nothing more.
struct OdometryParams {
  core::RobotParams robot;
  core::IntegrationMethod method = core::IntegrationMethod::exact;
  // The counts from the clock's tick digests, not from the wheel states
  // (odometry.input; in lockstep, by default).
  bool from_tick_digests = false;
};

class OdometryNode final : public Node {
 public:
  OdometryNode(const OdometryParams& params, NodeIo& io);

  bool ready() override;
  Verdict react(Clock::time_point now) override;
  std::optional<Clock::time_point> deadline() const override;

 private:
  struct Counts {
    std::int64_t counts;
    std::int64_t stamp_ns;
  };
  void resume_from(const msg::OdometryEstimate& estimate);
  void process_pairs();

  core::Odometry odometry_;
  core::SeqPairer<Counts> pairer_;
  core::StampInterval interval_;
  std::optional<std::uint64_t> last_seq_;
  core::PerWheel<Input<msg::WheelStatePubSubType>> state_readers_;
  Input<msg::TickDigestBatchPubSubType> digest_reader_;
  Output<msg::OdometryEstimatePubSubType> odometry_writer_;
  // The newest estimate once per react, for the launcher (topics::kMonitorOdometry).
  Output<msg::OdometryEstimatePubSubType> monitor_writer_;
  Input<msg::OdometryEstimatePubSubType> resume_reader_;
  std::optional<Clock::time_point> resume_deadline_;  // set while waiting for it
  CsvTrace trace_;
  log::Throttle gap_log_;
};

}  // namespace ddsbot::odometry
