#include "discovery_log.hpp"

#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>
#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace ros2_probe {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

const char* reliability_name(dds::ReliabilityQosPolicyKind kind) {
  return kind == dds::RELIABLE_RELIABILITY_QOS ? "reliable" : "best_effort";
}

const char* durability_name(dds::DurabilityQosPolicyKind kind) {
  switch (kind) {
    case dds::VOLATILE_DURABILITY_QOS:
      return "volatile";
    case dds::TRANSIENT_LOCAL_DURABILITY_QOS:
      return "transient_local";
    case dds::TRANSIENT_DURABILITY_QOS:
      return "transient";
    case dds::PERSISTENT_DURABILITY_QOS:
      return "persistent";
  }
  return "unknown";
}

// ROS 2 puts text such as "enclave=/;" in user_data; other bytes are escaped.
std::string user_data_text(const std::vector<rtps::octet>& bytes) {
  std::string text;
  for (rtps::octet byte : bytes) {
    if (byte >= 0x20 && byte < 0x7f && byte != '\\') {
      text += static_cast<char>(byte);
    } else {
      char escaped[5];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned>(byte));
      text += escaped;
    }
  }
  return text;
}

}  // namespace

struct DiscoveryLog::Endpoint {
  const char* kind;
  std::string topic;
  std::string type;
  dds::ReliabilityQosPolicyKind reliability;
  dds::DurabilityQosPolicyKind durability;
  rtps::GUID_t guid;
};

std::string guid_prefix_hex(const rtps::GuidPrefix_t& prefix) {
  return hex_bytes(prefix.value, rtps::GuidPrefix_t::size);
}

std::string guid_hex(const rtps::GUID_t& guid) {
  return guid_prefix_hex(guid.guidPrefix) + hex_bytes(guid.entityId.value, rtps::EntityId_t::size);
}

DiscoveryLog::DiscoveryLog(const std::filesystem::path& out_dir)
    : participants_(out_dir / "participants.csv", "guid_prefix,name,user_data"),
      endpoints_(out_dir / "endpoints.csv",
                 "kind,topic,type,reliability,durability,participant_guid_prefix,endpoint_guid") {}

void DiscoveryLog::ignore_prefix(const rtps::GuidPrefix_t& prefix) {
  std::lock_guard<std::mutex> lock(own_mutex_);
  own_prefixes_.push_back(prefix);
}

bool DiscoveryLog::is_own(const rtps::GuidPrefix_t& prefix) const {
  std::lock_guard<std::mutex> lock(own_mutex_);
  return std::find(own_prefixes_.begin(), own_prefixes_.end(), prefix) != own_prefixes_.end();
}

void DiscoveryLog::on_participant_discovery(dds::DomainParticipant* /*participant*/,
                                            rtps::ParticipantDiscoveryInfo&& info) {
  const rtps::ParticipantProxyData& data = info.info;
  if (info.status != rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT ||
      is_own(data.m_guid.guidPrefix)) {
    return;
  }
  CsvRow row;
  row.text(guid_prefix_hex(data.m_guid.guidPrefix))
      .text(data.m_participantName.to_string())
      .text(user_data_text(data.m_userData.data_vec()));
  participants_.write_line(row.str());
}

void DiscoveryLog::on_subscriber_discovery(dds::DomainParticipant* /*participant*/,
                                           rtps::ReaderDiscoveryInfo&& info) {
  if (info.status != rtps::ReaderDiscoveryInfo::DISCOVERED_READER) {
    return;
  }
  const rtps::ReaderProxyData& data = info.info;
  record_endpoint({"reader", data.topicName().to_string(), data.typeName().to_string(),
                   data.m_qos.m_reliability.kind, data.m_qos.m_durability.kind, data.guid()});
}

void DiscoveryLog::on_publisher_discovery(dds::DomainParticipant* /*participant*/,
                                          rtps::WriterDiscoveryInfo&& info) {
  if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) {
    return;
  }
  const rtps::WriterProxyData& data = info.info;
  record_endpoint({"writer", data.topicName().to_string(), data.typeName().to_string(),
                   data.m_qos.m_reliability.kind, data.m_qos.m_durability.kind, data.guid()});
}

void DiscoveryLog::record_endpoint(const Endpoint& endpoint) {
  if (is_own(endpoint.guid.guidPrefix)) {
    return;
  }
  CsvRow row;
  row.text(endpoint.kind)
      .text(endpoint.topic)
      .text(endpoint.type)
      .text(reliability_name(endpoint.reliability))
      .text(durability_name(endpoint.durability))
      .text(guid_prefix_hex(endpoint.guid.guidPrefix))
      .text(guid_hex(endpoint.guid));
  endpoints_.write_line(row.str());
}

}  // namespace ros2_probe
