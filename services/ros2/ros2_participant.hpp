// ddsbot-ros2's participant on the ROS 2 domain: ROS 2's topic names, type
// names and QoS, no partition, and the graph information (ros_discovery_info)
// that names its node for `ros2 node list`. Kept apart from the graph's
// participants: it may be on another domain, and is reached by other hosts.
#pragma once

#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <string>
#include <vector>

#include "ddsbot_dds/qos.hpp"
#include "ddsbot_node/log.hpp"
#include "ros2_link.hpp"
#include "ros2_names.hpp"

namespace ddsbot::ros2 {

struct Ros2ParticipantParams {
  int domain_id = 0;
  bool localhost_only = false;
  bool cmd_vel_stamped = true;
  bool publish_tf = true;
};

class Ros2Participant final : public Ros2Link {
 public:
  // Throws std::runtime_error if Fast DDS refuses (start-up only).
  Ros2Participant(const Ros2ParticipantParams& params, const Names& names);
  ~Ros2Participant() override;
  Ros2Participant(const Ros2Participant&) = delete;
  Ros2Participant& operator=(const Ros2Participant&) = delete;

  void write_odometry(Odometry& odometry) override;
  void write_tf(TfMessage& message) override;
  void write_tf_static(TfMessage& message) override;
  void write_joint_state(JointState& state) override;
  void write_diagnostics(DiagnosticArray& array) override;
  std::vector<Twist> take_cmd_vel() override;

  // Triggers when cmd_vel has data, to wake the service.
  eprosima::fastdds::dds::Condition& cmd_vel_condition();

 private:
  eprosima::fastdds::dds::Topic* topic(const std::string& dds_topic,
                                       eprosima::fastdds::dds::TypeSupport type);
  eprosima::fastdds::dds::DataWriter* make_writer(const std::string& dds_topic,
                                                  eprosima::fastdds::dds::TypeSupport type,
                                                  dds::Ros2Profile profile);
  void announce_node(const Names& names);
  template <typename Sample>
  void write(eprosima::fastdds::dds::DataWriter* writer, Sample& sample);

  bool stamped_;
  log::Throttle refused_log_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataWriter* odom_ = nullptr;
  eprosima::fastdds::dds::DataWriter* tf_ = nullptr;
  eprosima::fastdds::dds::DataWriter* tf_static_ = nullptr;
  eprosima::fastdds::dds::DataWriter* joint_states_ = nullptr;
  eprosima::fastdds::dds::DataWriter* diagnostics_ = nullptr;
  eprosima::fastdds::dds::DataWriter* discovery_info_ = nullptr;
  eprosima::fastdds::dds::DataReader* cmd_vel_ = nullptr;
};

}  // namespace ddsbot::ros2
