// The hardware's stand-in for the plant: it publishes the firmware's samples
// as wheel states, and sends the wheels' commands back as PWM, through the
// serial link. As the clock of hardware mode it ends the run at
// run.duration_s of firmware time.
#pragma once

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ddsbot_config/config.hpp"
#include "ddsbot_core/latency_histogram.hpp"
#include "ddsbot_node/csv_trace.hpp"
#include "ddsbot_node/node.hpp"
#include "ddsbot_node/command_guard.hpp"
#include "ddsbot_node/node_io.hpp"
#include "ddsbot_node/tick_digest.hpp"
#include "ddsbot_uno_link/command_assembler.hpp"
#include "ddsbot_uno_link/stamp_mapper.hpp"
#include "msg/LinkPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"
#include "serial_link.hpp"

namespace ddsbot::gateway {

struct GatewayParams {
  core::RobotParams robot;
  config::RobotHardware hardware;  // port, rate, wheel directions
  config::GatewaySection gateway;
  std::optional<std::uint64_t> last_tick;  // as the clock, the run ends here
  // The graph's own writers of each wheel's commands (wheel_command_writers);
  // empty: not guarded.
  core::PerWheel<std::set<std::string>> command_writers;
};

class GatewayNode final : public Node {
 public:
  // On the serial port of params.hardware.
  GatewayNode(const GatewayParams& params, NodeIo& io);
  // On `link` (a unit test's fake).
  GatewayNode(const GatewayParams& params, NodeIo& io, std::unique_ptr<LinkPort> link);

  bool ready() override;
  Verdict react(Clock::time_point now) override;
  std::optional<Clock::time_point> deadline() const override;
  void finish() override;
  void shutdown() override;
  std::vector<std::string> report() const override;
  std::string status_detail() const override;

 private:
  void publish(const protocol::Telemetry& t, Clock::time_point now);
  void take_commands();
  void send_due(Clock::time_point now);
  void publish_health();
  // The link down longer than gateway.max_outage_s fails the run.
  Verdict check_outage();
  std::uint64_t frames_lost() const;

  GatewayParams params_;
  eprosima::fastdds::dds::GuardCondition wake_;
  StampMapper mapper_;
  std::unique_ptr<LinkPort> link_;
  core::PerWheel<Output<msg::WheelStatePubSubType>> state_writers_;
  core::PerWheel<Input<msg::WheelCommandPubSubType>> command_readers_;
  Output<msg::LinkHealthPubSubType> health_writer_;
  TickDigestWriter digest_;
  CsvTrace trace_;
  CommandAssembler assembler_;
  std::optional<std::uint64_t> last_seq_;
  bool same_boot_ = false;  // last_counts_ are of the firmware's current boot
  core::PerWheel<std::int64_t> last_counts_;
  std::int64_t last_stamp_ns_ = 0;
  std::uint32_t command_seq_ = 0;
  std::uint64_t commands_sent_ = 0;
  std::uint64_t commands_incomplete_ = 0;
  protocol::Telemetry last_telemetry_{};
  core::LatencyHistogram round_trip_;
  core::LatencyHistogram turnaround_;  // publishing a sample to sending its command
  std::uint16_t missed_seen_ = 0;      // the firmware's deadlines_missed, this boot
  std::uint64_t deadlines_missed_ = 0;
  bool driver_fault_ = false;
  std::uint64_t driver_fault_samples_ = 0;
  Clock::time_point next_missed_warning_{};
  Clock::time_point next_health_{};
  double next_outage_warning_s_ = 1.0;
};

}  // namespace ddsbot::gateway
