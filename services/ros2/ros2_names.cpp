#include "ros2_names.hpp"

#include "ddsbot_config/tables.hpp"

namespace ddsbot::ros2 {

Names::Names(const config::Ros2Section& ros2, const std::string& robot_name)
    : namespace_(config::with_robot_name(ros2.ros_namespace, robot_name)) {
  const std::string prefix = config::with_robot_name(ros2.frame_prefix, robot_name);
  frames_.odom = prefix + ros2.odom_frame;
  frames_.base = prefix + ros2.base_frame;
  frames_.left_wheel = prefix + "left_wheel";
  frames_.right_wheel = prefix + "right_wheel";
}

std::string Names::qualified(const std::string& topic) const {
  return namespace_ == "/" ? "/" + topic : namespace_ + "/" + topic;
}

}  // namespace ddsbot::ros2
