#include "ddsbot_dds/exclusive_writer_watch.hpp"

#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>

#include <algorithm>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <iterator>
#include <sstream>

namespace ddsbot::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::WriterDiscoveryInfo;

void ExclusiveWriterWatch::watch(const std::string& topic_name) {
  std::lock_guard<std::mutex> lock(mutex_);
  topics_.insert(topic_name);
  const auto other = others_.find(topic_name);
  if (other != others_.end()) flag(topic_name, other->second);
}

bool ExclusiveWriterWatch::conflict_gone() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return conflict_gone_;
}

void ExclusiveWriterWatch::forget(const std::string& writer) {
  for (auto it = others_.begin(); it != others_.end();) {
    it = it->second == writer ? others_.erase(it) : std::next(it);
  }
  if (conflict_ && writer == conflict_writer_) {
    conflict_gone_ = true;
    condition_.set_trigger_value(true);
  }
}

void ExclusiveWriterWatch::flag(const std::string& topic, const std::string& writer) {
  if (conflict_) return;
  conflict_writer_ = writer;
  conflict_ = "another participant (" + writer + ") also writes " + topic +
              " in this run: two plants or gateways in one graph?";
  condition_.set_trigger_value(true);
}

std::optional<std::string> ExclusiveWriterWatch::conflict() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return conflict_;
}

void ExclusiveWriterWatch::on_participant_discovery(
    fdds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  if (info.status != eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) {
    return;
  }
  std::ostringstream prefix;
  prefix << info.info.m_guid.guidPrefix;
  std::lock_guard<std::mutex> lock(mutex_);
  names_[prefix.str()] = info.info.m_participantName.to_string();
}

void ExclusiveWriterWatch::on_publisher_discovery(fdds::DomainParticipant* participant,
                                                  WriterDiscoveryInfo&& info) {
  const auto& writer = info.info;
  if (writer.guid().guidPrefix == participant->guid().guidPrefix) return;  // our own
  std::ostringstream guid;
  guid << writer.guid();
  if (info.status == WriterDiscoveryInfo::REMOVED_WRITER) {
    std::lock_guard<std::mutex> lock(mutex_);
    forget(guid.str());
    return;
  }
  if (info.status != WriterDiscoveryInfo::DISCOVERED_WRITER) return;
  const std::string topic = writer.topicName().to_string();
  // An empty partition list is the default partition, named "".
  const auto names = writer.m_qos.m_partition.names();
  const bool same_run = names.empty()
                            ? partition_.empty()
                            : std::find(names.begin(), names.end(), partition_) != names.end();
  if (!same_run) return;
  std::ostringstream prefix;
  prefix << writer.guid().guidPrefix;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto name = names_.find(prefix.str());
  if (!ignored_name_.empty() && name != names_.end() && name->second == ignored_name_) return;
  others_.emplace(topic, guid.str());
  if (topics_.count(topic) != 0) flag(topic, guid.str());
}

}  // namespace ddsbot::dds
