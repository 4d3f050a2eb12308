#include "cmd_vel_publisher.hpp"

#include <cstdint>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "line_file.hpp"
#include "ros2_interfacesPubSubTypes.h"
#include "wire_participant.hpp"

namespace ros2_probe {
namespace dds = eprosima::fastdds::dds;
namespace geometry = geometry_msgs::msg::dds_;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

geometry::Twist_ make_twist(const CmdVel& cmd_vel) {
  geometry::Twist_ twist;
  twist.linear().x(cmd_vel.linear_m_per_s);
  twist.angular().z(cmd_vel.angular_rad_per_s);
  return twist;
}

builtin_interfaces::msg::dds_::Time_ realtime_stamp() {
  const std::int64_t now_ns = realtime_now_ns();
  builtin_interfaces::msg::dds_::Time_ stamp;
  stamp.sec(static_cast<std::int32_t>(now_ns / 1'000'000'000));
  stamp.nanosec(static_cast<std::uint32_t>(now_ns % 1'000'000'000));
  return stamp;
}

}  // namespace

CmdVelPublisher::CmdVelPublisher(dds::DomainParticipant* participant, dds::Publisher* publisher,
                                 const std::string& topic_name, CmdVelType type)
    : type_(type) {
  dds::TypeSupport type_support(
      type == CmdVelType::stamped
          ? static_cast<dds::TopicDataType*>(new geometry::TwistStamped_PubSubType())
          : static_cast<dds::TopicDataType*>(new geometry::Twist_PubSubType()));
  if (type_support.register_type(participant) != ReturnCode_t::RETCODE_OK) {
    return;
  }
  dds::Topic* topic =
      participant->create_topic(topic_name, type_support.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (topic != nullptr) {
    writer_ = publisher->create_datawriter(topic, cmd_vel_writer_qos());
  }
}

bool CmdVelPublisher::publish(const CmdVel& cmd_vel) {
  bool written = false;
  if (type_ == CmdVelType::stamped) {
    geometry::TwistStamped_ message;
    message.header().stamp(realtime_stamp());
    message.header().frame_id("");
    message.twist(make_twist(cmd_vel));
    written = writer_->write(&message);
  } else {
    geometry::Twist_ message = make_twist(cmd_vel);
    written = writer_->write(&message);
  }
  if (written) {
    ++published_count_;
  }
  return written;
}

void CmdVelPublisher::wait_delivered(double timeout_s) {
  const auto whole_s = static_cast<std::int32_t>(timeout_s);
  const auto rest_ns = static_cast<std::uint32_t>((timeout_s - whole_s) * 1e9);
  writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(whole_s, rest_ns));
}

bool CmdVelPublisher::matched() const {
  eprosima::fastdds::dds::PublicationMatchedStatus status;
  return writer_ != nullptr && writer_->get_publication_matched_status(status) ==
                                   eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK &&
         status.current_count > 0;
}

}  // namespace ros2_probe
