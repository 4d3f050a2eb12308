// ROS 2's names for the robot: topics under the namespace, mapped to DDS as
// ROS 2 maps them ("rt" + the fully qualified name, the "Topic and Service
// name mapping to DDS" design article), and frames under the prefix. The one
// place ddsbot-ros2's names are made.
#pragma once

#include <string>

#include "ddsbot_config/config.hpp"

namespace ddsbot::ros2 {

// The robot's topics, by their ROS 2 name relative to the namespace.
inline constexpr const char* kOdomTopic = "odom";
inline constexpr const char* kTfTopic = "tf";
inline constexpr const char* kTfStaticTopic = "tf_static";
inline constexpr const char* kJointStatesTopic = "joint_states";
inline constexpr const char* kDiagnosticsTopic = "diagnostics";
inline constexpr const char* kCmdVelTopic = "cmd_vel";
// ROS 2's graph information: a DDS topic of its own, outside the "rt" names.
inline constexpr const char* kDiscoveryInfoTopic = "ros_discovery_info";
// The node `ros2 node list` shows, in the namespace.
inline constexpr const char* kNodeName = "ddsbot";
inline constexpr const char* kLeftWheelJoint = "left_wheel_joint";
inline constexpr const char* kRightWheelJoint = "right_wheel_joint";

struct Frames {
  std::string odom;         // prefix + ros2.odom_frame
  std::string base;         // prefix + ros2.base_frame
  std::string left_wheel;   // prefix + "left_wheel"
  std::string right_wheel;  // prefix + "right_wheel"
};

class Names {
 public:
  // ros2.namespace and ros2.frame_prefix with {robot} as robot.name.
  Names(const config::Ros2Section& ros2, const std::string& robot_name);

  const std::string& ros_namespace() const { return namespace_; }  // "/" or "/a/b"
  // The fully qualified ROS 2 name: "/robot_a/odom", or "/odom" at the root.
  std::string qualified(const std::string& topic) const;
  // Its DDS topic: "rt/robot_a/odom".
  std::string dds_topic(const std::string& topic) const { return "rt" + qualified(topic); }
  const Frames& frames() const { return frames_; }

 private:
  std::string namespace_;
  Frames frames_;
};

}  // namespace ddsbot::ros2
