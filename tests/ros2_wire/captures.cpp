#include "captures.hpp"

#include <fastdds/dds/topic/Topic.hpp>

#include "raw_payload_type.hpp"

namespace ros2_probe {
namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

dds::DataReader* create_reader(dds::DomainParticipant* participant, dds::Subscriber* subscriber,
                               dds::TypeSupport type, const std::string& topic_name,
                               const dds::DataReaderQos& qos) {
  // tf and tf_static share TFMessage_: a second TypeSupport under the same
  // name would be refused, so the one registered first is reused.
  const std::string type_name = type.get_type_name();
  if (!participant->find_type(type_name).empty()) {
    type = participant->find_type(type_name);
  } else if (type.register_type(participant) != ReturnCode_t::RETCODE_OK) {
    return nullptr;
  }
  dds::Topic* topic = participant->create_topic(topic_name, type_name, dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) {
    return nullptr;
  }
  return subscriber->create_datareader(topic, qos);
}

RawCapture::RawCapture(dds::DataReader* reader, const std::filesystem::path& hex_path,
                       std::uint32_t keep_count)
    : Capture(reader), hex_lines_(hex_path, ""), keep_count_(keep_count) {}

void RawCapture::take_all() {
  RawSample sample;
  dds::SampleInfo info;
  while (reader()->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) {
      continue;
    }
    if (hex_lines_.line_count() < keep_count_) {
      hex_lines_.write_line(hex_bytes(sample.bytes.data(), sample.bytes.size()));
    }
    count_sample();
  }
}

}  // namespace ros2_probe
