#include "raw_payload_type.hpp"

#include <cstring>

namespace ros2_probe {

RawPayloadType::RawPayloadType(const std::string& ros_dds_type_name) {
  setName(ros_dds_type_name.c_str());
  m_typeSize = max_payload_bytes;
  m_isGetKeyDefined = false;
  // No type object for this name: matching is by type name only, as with ROS 2.
  auto_fill_type_object(false);
  auto_fill_type_information(false);
}

bool RawPayloadType::serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) {
  const auto* sample = static_cast<const RawSample*>(data);
  if (sample->bytes.size() > payload->max_size) {
    return false;
  }
  std::memcpy(payload->data, sample->bytes.data(), sample->bytes.size());
  payload->length = static_cast<std::uint32_t>(sample->bytes.size());
  return true;
}

bool RawPayloadType::deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload,
                                 void* data) {
  auto* sample = static_cast<RawSample*>(data);
  sample->bytes.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<std::uint32_t()> RawPayloadType::getSerializedSizeProvider(void* /*data*/) {
  return [] { return max_payload_bytes; };
}

void* RawPayloadType::createData() { return new RawSample(); }

void RawPayloadType::deleteData(void* data) { delete static_cast<RawSample*>(data); }

bool RawPayloadType::getKey(void* /*data*/, eprosima::fastrtps::rtps::InstanceHandle_t* /*handle*/,
                            bool /*force_md5*/) {
  return false;
}

}  // namespace ros2_probe
