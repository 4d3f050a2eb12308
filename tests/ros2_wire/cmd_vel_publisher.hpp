// Publishes velocity commands on rt/<ns>/cmd_vel as a ROS 2 teleop node
// would: geometry_msgs/TwistStamped (stamped with the wall clock, as ROS 2
// Jazzy's default) or plain geometry_msgs/Twist.
#pragma once

#include <cstddef>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <string>

#include "probe_options.hpp"

namespace ros2_probe {

class CmdVelPublisher {
 public:
  // Check is_ready() after construction.
  CmdVelPublisher(eprosima::fastdds::dds::DomainParticipant* participant,
                  eprosima::fastdds::dds::Publisher* publisher, const std::string& topic_name,
                  CmdVelType type);
  bool is_ready() const { return writer_ != nullptr; }
  // linear.x and angular.z; the other components are zero.
  bool publish(const CmdVel& cmd_vel);
  std::size_t published_count() const { return published_count_; }
  // A reader of cmd_vel has matched this writer.
  bool matched() const;
  // Waits until every reader acknowledged what was written, at most timeout_s.
  void wait_delivered(double timeout_s);

 private:
  CmdVelType type_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::size_t published_count_ = 0;
};

}  // namespace ros2_probe
