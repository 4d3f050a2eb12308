// ddsbot-ros2's node: the graph's wheel states, odometry and statuses out
// to ROS 2 as odom, tf, tf_static, joint_states and diagnostics, and ROS 2's
// cmd_vel in as the body command, stamped with the newest wheel state's
// stamp (message time). The controllers' limiter and setpoint timeout apply
// to it as to any body command: a cmd_vel publisher that stops stops the
// robot.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "ddsbot_config/config.hpp"
#include "ddsbot_core/odometry_covariance.hpp"
#include "ddsbot_core/seq_pairer.hpp"
#include "ddsbot_node/csv_trace.hpp"
#include "ddsbot_node/node.hpp"
#include "ddsbot_node/node_io.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/LinkPubSubTypes.h"
#include "msg/StatusPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"
#include "ros2_link.hpp"
#include "ros2_names.hpp"

namespace ddsbot::ros2 {

// A service that has said nothing for this long shows as stale.
inline constexpr auto kStatusStaleAfter = std::chrono::seconds(3);

struct Ros2NodeParams {
  core::RobotParams robot;
  std::string robot_name;
  config::Ros2Section ros2;
  bool hardware = false;  // the link's health is in the diagnostics
};

class Ros2Node final : public Node {
 public:
  // `link`: ROS 2's side; null when the node is only described (--print-io).
  Ros2Node(const Ros2NodeParams& params, NodeIo& io, std::unique_ptr<Ros2Link> link);

  Verdict start(Clock::time_point now) override;
  Verdict react(Clock::time_point now) override;
  void shutdown() override;
  std::vector<std::string> report() const override;

 private:
  struct Health {
    ServiceHealth said;
    Clock::time_point heard;
  };
  void take_wheel_states();
  void take_odometry();
  void take_statuses(Clock::time_point now);
  void publish_diagnostics(Clock::time_point now);
  void take_cmd_vel();
  void write_body(const core::BodyTwist& twist);

  Ros2NodeParams params_;
  Names names_;
  core::OdometryCovariance covariance_;
  std::unique_ptr<Ros2Link> link_;
  core::PerWheel<Input<msg::WheelStatePubSubType>> state_readers_;
  Input<msg::OdometryEstimatePubSubType> odometry_reader_;
  Input<msg::ServiceStatusPubSubType> status_reader_;
  Input<msg::LinkHealthPubSubType> link_reader_;
  Output<msg::BodyCommandPubSubType> body_writer_;
  CsvTrace trace_;

  core::SeqPairer<msg::WheelState> pairer_;
  std::map<std::int64_t, std::int64_t> left_written_ns_;  // stamp -> when it was written
  std::int64_t newest_stamp_ns_ = 0;
  std::optional<std::int64_t> next_diagnostics_ns_;
  std::map<std::string, Health> services_;
  std::optional<msg::LinkHealth> link_health_;
  std::uint64_t body_seq_ = 0;
  bool driven_ = false;  // a cmd_vel moved it: stop it at the end
  std::uint64_t odometry_sent_ = 0, joint_states_sent_ = 0, diagnostics_sent_ = 0;
  std::uint64_t cmd_vel_taken_ = 0, cmd_vel_refused_ = 0, cmd_vel_other_axes_ = 0;
};

}  // namespace ddsbot::ros2
