// ddsbot's samples as ROS 2's messages, and ROS 2's twists as ddsbot's body
// command: plain conversions, no DDS.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ddsbot_core/kinematics.hpp"
#include "ddsbot_core/odometry_covariance.hpp"
#include "ddsbot_core/robot.hpp"
#include "msg/Body.h"
#include "msg/Link.h"
#include "msg/Status.h"
#include "msg/Wheel.h"
#include "ros2/diagnostic_msgs.h"
#include "ros2/geometry_msgs.h"
#include "ros2/nav_msgs.h"
#include "ros2/sensor_msgs.h"
#include "ros2/tf2_msgs.h"
#include "ros2_names.hpp"

namespace ddsbot::ros2 {

using RosTime = builtin_interfaces::msg::dds_::Time_;
using Odometry = nav_msgs::msg::dds_::Odometry_;
using TfMessage = tf2_msgs::msg::dds_::TFMessage_;
using JointState = sensor_msgs::msg::dds_::JointState_;
using DiagnosticArray = diagnostic_msgs::msg::dds_::DiagnosticArray_;
using DiagnosticStatus = diagnostic_msgs::msg::dds_::DiagnosticStatus_;
using Twist = geometry_msgs::msg::dds_::Twist_;
using TwistStamped = geometry_msgs::msg::dds_::TwistStamped_;

// diagnostic_msgs/DiagnosticStatus's levels.
enum class Level : std::uint8_t { ok = 0, warn = 1, error = 2, stale = 3 };

// builtin_interfaces/Time: nanosec in [0, 1e9) also before 0.
RosTime ros_time(std::int64_t stamp_ns);

// nav_msgs/Odometry: the pose in frames.odom, the twist in frames.base.
Odometry to_odometry(const msg::OdometryEstimate& estimate, const Frames& frames,
                     const core::OdometryCovariance& covariance);
// tf: odom -> base_link at the estimate.
TfMessage odom_transform(const msg::OdometryEstimate& estimate, const Frames& frames);
// tf_static: base_link -> each wheel's axle (base_link on the ground midway
// between the wheels, x forward, y left).
TfMessage wheel_mounts(const core::RobotParams& robot, const Frames& frames);
// sensor_msgs/JointState of both wheels at one tick (stamped at the left's).
JointState joint_state(const msg::WheelState& left, const msg::WheelState& right,
                       const std::string& frame_id);

// What one service said last, for diagnostics.
struct ServiceHealth {
  std::string service;
  msg::ServiceState state = msg::SERVICE_STARTING;
  std::string detail;
  bool stale = false;  // no heartbeat for a while
};
DiagnosticStatus service_diagnostic(const ServiceHealth& health, const std::string& robot_name);
DiagnosticStatus link_diagnostic(const msg::LinkHealth& health, const std::string& robot_name);

// The body command a cmd_vel asks for: its forward speed and yaw rate (a
// differential drive makes no other motion; the rest is reported, not
// driven). nullopt if a component is not finite: a garbled command.
struct CmdVel {
  core::BodyTwist twist;
  bool other_axes = false;  // a lateral, vertical, roll or pitch component was not 0
};
std::optional<CmdVel> from_twist(const Twist& twist);

}  // namespace ddsbot::ros2
