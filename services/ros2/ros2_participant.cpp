#include "ros2_participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <stdexcept>

#include "ros2/diagnostic_msgsPubSubTypes.h"
#include "ros2/geometry_msgsPubSubTypes.h"
#include "ros2/nav_msgsPubSubTypes.h"
#include "ros2/rmw_dds_commonPubSubTypes.h"
#include "ros2/sensor_msgsPubSubTypes.h"
#include "ros2/tf2_msgsPubSubTypes.h"

namespace ddsbot::ros2 {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

void check(const void* entity, const std::string& what) {
  if (entity == nullptr) throw std::runtime_error("Fast DDS refused the ROS 2 " + what);
}

rmw_dds_common::msg::dds_::Gid_ gid_of(const eprosima::fastrtps::rtps::GUID_t& guid) {
  rmw_dds_common::msg::dds_::Gid_ gid;
  std::array<std::uint8_t, 16> data{};
  for (std::size_t i = 0; i < guid.guidPrefix.size; ++i) data[i] = guid.guidPrefix.value[i];
  for (std::size_t i = 0; i < guid.entityId.size; ++i) {
    data[guid.guidPrefix.size + i] = guid.entityId.value[i];
  }
  gid.data(data);
  return gid;
}

}  // namespace

// A refused write is logged, at most once a second: ROS 2's side never
// stops the graph.
template <typename Sample>
void Ros2Participant::write(fdds::DataWriter* writer, Sample& sample) {
  if (writer == nullptr || writer->write(&sample)) return;
  if (refused_log_.allow()) {
    log::warn("DDS refused a sample on %s (%llu more not logged)",
              writer->get_topic()->get_name().c_str(),
              static_cast<unsigned long long>(refused_log_.suppressed()));
  }
}

Ros2Participant::Ros2Participant(const Ros2ParticipantParams& params, const Names& names)
    : stamped_(params.cmd_vel_stamped) {
  participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<fdds::DomainId_t>(params.domain_id), dds::ros2_participant_qos("ddsbot_ros2", params.localhost_only));
  check(participant_, "participant (domain " + std::to_string(params.domain_id) + ")");
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  check(publisher_, "publisher");
  check(subscriber_, "subscriber");
  using dds::Ros2Profile;
  odom_ = make_writer(names.dds_topic(kOdomTopic),
                      fdds::TypeSupport(new nav_msgs::msg::dds_::Odometry_PubSubType()),
                      Ros2Profile::default_profile);
  const fdds::TypeSupport tf_type(new tf2_msgs::msg::dds_::TFMessage_PubSubType());
  if (params.publish_tf) {
    tf_ = make_writer(names.dds_topic(kTfTopic), tf_type, Ros2Profile::default_profile);
  }
  tf_static_ = make_writer(names.dds_topic(kTfStaticTopic), tf_type, Ros2Profile::latched);
  joint_states_ = make_writer(names.dds_topic(kJointStatesTopic),
                              fdds::TypeSupport(new sensor_msgs::msg::dds_::JointState_PubSubType()),
                              Ros2Profile::default_profile);
  diagnostics_ = make_writer(
      names.dds_topic(kDiagnosticsTopic),
      fdds::TypeSupport(new diagnostic_msgs::msg::dds_::DiagnosticArray_PubSubType()),
      Ros2Profile::default_profile);
  const fdds::TypeSupport twist_type =
      stamped_ ? fdds::TypeSupport(new geometry_msgs::msg::dds_::TwistStamped_PubSubType())
               : fdds::TypeSupport(new geometry_msgs::msg::dds_::Twist_PubSubType());
  const std::string cmd_vel_topic = names.dds_topic(kCmdVelTopic);
  cmd_vel_ = subscriber_->create_datareader(topic(cmd_vel_topic, twist_type),
                                            dds::ros2_reader_qos(Ros2Profile::default_profile));
  check(cmd_vel_, "reader of " + cmd_vel_topic);
  cmd_vel_->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
  discovery_info_ = make_writer(
      kDiscoveryInfoTopic,
      fdds::TypeSupport(new rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_PubSubType()),
      Ros2Profile::latched);
  announce_node(names);
}

Ros2Participant::~Ros2Participant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

// tf and tf_static share a type; each name is one topic.
fdds::Topic* Ros2Participant::topic(const std::string& dds_topic, fdds::TypeSupport type) {
  type.register_type(participant_);
  fdds::Topic* made =
      participant_->create_topic(dds_topic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  check(made, "topic " + dds_topic);
  return made;
}

fdds::DataWriter* Ros2Participant::make_writer(const std::string& dds_topic,
                                               fdds::TypeSupport type, dds::Ros2Profile profile) {
  fdds::DataWriter* writer =
      publisher_->create_datawriter(topic(dds_topic, type), dds::ros2_writer_qos(profile));
  check(writer, "writer of " + dds_topic);
  return writer;
}

// ROS 2's participants each say which nodes they hold, and those nodes'
// readers and writers, on ros_discovery_info: this is how `ros2 node list`
// and `ros2 node info` find a node. Said once; the writer is latched.
void Ros2Participant::announce_node(const Names& names) {
  rmw_dds_common::msg::dds_::NodeEntitiesInfo_ node;
  node.node_namespace(names.ros_namespace());
  node.node_name(kNodeName);
  node.reader_gid_seq().push_back(gid_of(cmd_vel_->guid()));
  for (fdds::DataWriter* writer : {odom_, tf_, tf_static_, joint_states_, diagnostics_}) {
    if (writer != nullptr) node.writer_gid_seq().push_back(gid_of(writer->guid()));
  }
  rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_ info;
  info.gid(gid_of(participant_->guid()));
  info.node_entities_info_seq().push_back(node);
  write(discovery_info_, info);
}

void Ros2Participant::write_odometry(Odometry& odometry) { write(odom_, odometry); }
void Ros2Participant::write_tf(TfMessage& message) { write(tf_, message); }
void Ros2Participant::write_tf_static(TfMessage& message) { write(tf_static_, message); }
void Ros2Participant::write_joint_state(JointState& state) { write(joint_states_, state); }
void Ros2Participant::write_diagnostics(DiagnosticArray& array) { write(diagnostics_, array); }

std::vector<Twist> Ros2Participant::take_cmd_vel() {
  std::vector<Twist> twists;
  fdds::SampleInfo info;
  if (stamped_) {
    TwistStamped sample;
    while (cmd_vel_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) twists.push_back(sample.twist());
    }
  } else {
    Twist sample;
    while (cmd_vel_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) twists.push_back(sample);
    }
  }
  return twists;
}

fdds::Condition& Ros2Participant::cmd_vel_condition() { return cmd_vel_->get_statuscondition(); }

}  // namespace ddsbot::ros2
