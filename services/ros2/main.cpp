// ddsbot-ros2: the robot on ROS 2's topics, types and QoS, with no ROS 2
// installed: odom, tf, tf_static, joint_states and diagnostics out, cmd_vel
// in (docs/ros2.md).
#include "ddsbot_node/service_main.hpp"
#include "ros2_node.hpp"
#include "ros2_participant.hpp"

int main(int argc, char** argv) {
  ddsbot::ServiceMain service(
      "ddsbot-ros2: the robot for ROS 2 tools (ros2 topic, RViz, teleop_twist_keyboard, Nav2) "
      "on the ROS 2 domain ros2.domain_id, under ros2.namespace; cmd_vel drives it",
      "ros2");
  return service.run(argc, argv, [&](const ddsbot::config::Config& config, ddsbot::NodeIo& io) {
    namespace ros2 = ddsbot::ros2;
    ros2::Ros2NodeParams params;
    params.robot = config.robot;
    params.robot_name = config.robot_name;
    params.ros2 = config.ros2;
    params.hardware = config.mode == ddsbot::config::Mode::hardware;
    std::unique_ptr<ros2::Ros2Participant> link;
    if (!io.context().describe_only) {
      ros2::Ros2ParticipantParams link_params;
      link_params.domain_id = config.ros2.domain_id;
      link_params.localhost_only = config.ros2.discovery == ddsbot::config::Ros2Discovery::localhost;
      link_params.cmd_vel_stamped = config.ros2.cmd_vel_stamped;
      link_params.publish_tf = config.ros2.publish_tf;
      link = std::make_unique<ros2::Ros2Participant>(link_params,
                                                     ros2::Names(config.ros2, config.robot_name));
      io.wake_on(link->cmd_vel_condition());
    }
    return std::make_unique<ros2::Ros2Node>(params, io, std::move(link));
  });
}
