#include "ddsbot_dds/writer_watch.hpp"

#include <fnmatch.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <iterator>
#include <sstream>

namespace ddsbot::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::GUID_t;
using eprosima::fastrtps::rtps::GuidPrefix_t;
using eprosima::fastrtps::rtps::WriterDiscoveryInfo;

void WriterWatch::set_own(const GuidPrefix_t& prefix) {
  std::lock_guard<std::mutex> lock(mutex_);
  own_prefix_ = prefix;
}

void WriterWatch::watch(const std::string& topic_name) {
  std::lock_guard<std::mutex> lock(mutex_);
  exclusive_.insert(topic_name);
  const auto [first, last] = others_.equal_range(topic_name);
  for (auto it = first; it != last; ++it) check(topic_name, it->second);
}

void WriterWatch::guard(const std::string& topic_name, std::set<std::string> writers) {
  std::lock_guard<std::mutex> lock(mutex_);
  guarded_[topic_name] = std::move(writers);
  const auto [first, last] = others_.equal_range(topic_name);
  for (auto it = first; it != last; ++it) check(topic_name, it->second);
}

bool WriterWatch::admits(const std::string& topic_name, const GUID_t& writer) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto guard = guarded_.find(topic_name);
  if (guard == guarded_.end() || writer.guidPrefix == own_prefix_) return true;
  const auto name = names_.find(writer.guidPrefix);
  return name != names_.end() && guard->second.count(name->second) != 0;
}

bool WriterWatch::conflict_gone() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return conflict_gone_;
}

void WriterWatch::forget(const std::string& writer) {
  for (auto it = others_.begin(); it != others_.end();) {
    it = it->second.guid == writer ? others_.erase(it) : std::next(it);
  }
  if (conflict_ && writer == conflict_writer_) {
    conflict_gone_ = true;
    condition_.set_trigger_value(true);
  }
}

void WriterWatch::check(const std::string& topic, const OtherWriter& writer) {
  const std::string who =
      (!writer.participant    ? std::string("an undiscovered participant")
       : writer.participant->empty() ? std::string("an unnamed participant")
                                     : "participant \"" + *writer.participant + "\"") +
      " (writer " + writer.guid + ")";
  if (exclusive_.count(topic) != 0) {
    flag("another participant, " + who + ", also writes " + topic +
             " in this run: two plants or gateways in one graph?",
         writer.guid);
    return;
  }
  const auto guard = guarded_.find(topic);
  if (guard == guarded_.end() || (writer.participant && guard->second.count(*writer.participant) != 0)) {
    return;
  }
  std::string own;
  for (const std::string& name : guard->second) own += (own.empty() ? "" : " or ") + name;
  flag(who + " writes " + topic + " in this run, and is not the graph's own writer of it (" +
           (own.empty() ? "none in this config" : own) + "); none of its samples is applied",
       writer.guid);
}

void WriterWatch::flag(std::string why, const std::string& writer) {
  if (conflict_) return;
  conflict_writer_ = writer;
  conflict_ = std::move(why);
  condition_.set_trigger_value(true);
}

std::optional<std::string> WriterWatch::conflict() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return conflict_;
}

bool WriterWatch::in_run(const std::vector<std::string>& partitions) const {
  // As Fast DDS matches partitions: a writer with none is in the default
  // partition "", and either side's name may be a wildcard pattern
  // ("ddsbot-run-*" reaches every run).
  const auto matches = [&](const std::string& name) {
    return fnmatch(name.c_str(), partition_.c_str(), 0) == 0 ||
           fnmatch(partition_.c_str(), name.c_str(), 0) == 0;
  };
  if (partitions.empty()) return matches("");
  for (const std::string& name : partitions) {
    if (matches(name)) return true;
  }
  return false;
}

void WriterWatch::on_participant_discovery(
    fdds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  if (info.status != eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) {
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  names_[info.info.m_guid.guidPrefix] = info.info.m_participantName.to_string();
}

void WriterWatch::on_publisher_discovery(fdds::DomainParticipant* participant,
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
  if (!in_run(writer.m_qos.m_partition.names())) return;
  const std::string topic = writer.topicName().to_string();
  std::lock_guard<std::mutex> lock(mutex_);
  const auto name = names_.find(writer.guid().guidPrefix);
  OtherWriter other{guid.str(), std::nullopt};
  if (name != names_.end()) other.participant = name->second;
  if (!ignored_name_.empty() && other.participant == ignored_name_) return;
  check(topic, other);
  others_.emplace(topic, std::move(other));
}

}  // namespace ddsbot::dds
