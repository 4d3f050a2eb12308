// Records what the product announces in DDS discovery: every remote
// participant (participants.csv) and every remote DataWriter and DataReader
// with its topic, type and QoS (endpoints.csv). This is what a ROS 2 graph
// tool (ros2 topic list -v) would see; the probe's own entities are left out.
#pragma once

#include <cstddef>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <filesystem>
#include <mutex>
#include <vector>

#include "line_file.hpp"

namespace ros2_probe {

class DiscoveryLog : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  explicit DiscoveryLog(const std::filesystem::path& out_dir);

  // Entities under this prefix are the probe's own and are not recorded.
  void ignore_prefix(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);
  std::size_t participant_count() const { return participants_.line_count(); }
  std::size_t endpoint_count() const { return endpoints_.line_count(); }

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;

 private:
  struct Endpoint;
  bool is_own(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const;
  void record_endpoint(const Endpoint& endpoint);

  mutable std::mutex own_mutex_;
  std::vector<eprosima::fastrtps::rtps::GuidPrefix_t> own_prefixes_;
  LineFile participants_;
  LineFile endpoints_;
};

std::string guid_prefix_hex(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);
// Prefix then entity id, 16 bytes: the same bytes ROS 2 (Iron and later) puts
// in an rmw_dds_common Gid, so endpoints.csv and discovery_info.csv compare.
std::string guid_hex(const eprosima::fastrtps::rtps::GUID_t& guid);

}  // namespace ros2_probe
