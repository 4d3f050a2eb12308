// Discovery-time check that nobody else in this run writes a topic that must
// have one writer. It listens to the participant's discovery of remote
// writers, so it costs nothing per sample.
#pragma once

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <mutex>
#include <optional>
#include <set>
#include <string>

namespace ddsbot::dds {

class ExclusiveWriterWatch : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  explicit ExclusiveWriterWatch(std::string partition) : partition_(std::move(partition)) {}

  void watch(const std::string& topic_name);
  std::optional<std::string> conflict() const;
  eprosima::fastdds::dds::GuardCondition& condition() { return condition_; }

  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;

 private:
  std::string partition_;
  mutable std::mutex mutex_;
  std::set<std::string> topics_;
  std::optional<std::string> conflict_;
  eprosima::fastdds::dds::GuardCondition condition_;
};

}  // namespace ddsbot::dds
