// What ddsbot-ros2's node says to ROS 2 and hears from it. The service's
// link is a participant on the ROS 2 domain (ros2_participant.hpp); a unit
// test's is a fake that keeps what was written.
#pragma once

#include <vector>

#include "ros2_messages.hpp"

namespace ddsbot::ros2 {

class Ros2Link {
 public:
  virtual ~Ros2Link() = default;
  virtual void write_odometry(Odometry& odometry) = 0;
  virtual void write_tf(TfMessage& message) = 0;
  virtual void write_tf_static(TfMessage& message) = 0;
  virtual void write_joint_state(JointState& state) = 0;
  virtual void write_diagnostics(DiagnosticArray& array) = 0;
  // The twists of cmd_vel that came since the last call, oldest first.
  virtual std::vector<Twist> take_cmd_vel() = 0;
};

}  // namespace ddsbot::ros2
