// A DDS type that keeps a sample's serialized payload exactly as it came off
// the wire, encapsulation header included, under any type name (here ROS 2's,
// so that it matches the product's writers). The bytes are then checked by a
// decoder that shares nothing with Fast DDS (decode.mjs).
#pragma once

#include <cstdint>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <string>
#include <vector>

namespace ros2_probe {

struct RawSample {
  std::vector<std::uint8_t> bytes;  // encapsulation header + CDR body
};

class RawPayloadType : public eprosima::fastdds::dds::TopicDataType {
 public:
  // Enough for any odometry, TF or joint state sample of a small robot.
  static constexpr std::uint32_t max_payload_bytes = 64 * 1024;

  explicit RawPayloadType(const std::string& ros_dds_type_name);

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  // ROS 2 topics are keyless: there is no key to compute.
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5 = false) override;
};

}  // namespace ros2_probe
