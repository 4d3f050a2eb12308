#include "ddsbot_dds/exclusive_writer_watch.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <algorithm>
#include <sstream>

namespace ddsbot::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::WriterDiscoveryInfo;

void ExclusiveWriterWatch::watch(const std::string& topic_name) {
  std::lock_guard<std::mutex> lock(mutex_);
  topics_.insert(topic_name);
}

std::optional<std::string> ExclusiveWriterWatch::conflict() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return conflict_;
}

void ExclusiveWriterWatch::on_publisher_discovery(fdds::DomainParticipant* participant,
                                                  WriterDiscoveryInfo&& info) {
  if (info.status != WriterDiscoveryInfo::DISCOVERED_WRITER) return;
  const auto& writer = info.info;
  if (writer.guid().guidPrefix == participant->guid().guidPrefix) return;  // our own
  const std::string topic = writer.topicName().to_string();
  // An empty partition list is the default partition, named "".
  const auto names = writer.m_qos.m_partition.names();
  const bool same_run = names.empty() ? partition_.empty()
                                      : std::find(names.begin(), names.end(), partition_) !=
                                            names.end();
  std::lock_guard<std::mutex> lock(mutex_);
  if (!same_run || topics_.count(topic) == 0 || conflict_) return;
  std::ostringstream guid;
  guid << writer.guid();
  conflict_ = "another participant (" + guid.str() + ") also writes " + topic +
              " in this run: two plants or gateways in one graph?";
  condition_.set_trigger_value(true);
}

}  // namespace ddsbot::dds
