// Discovery-time check that nobody else in this run writes a topic that must
// have one writer. It listens to the participant's discovery of remote
// writers, so it costs nothing per sample.
#pragma once

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>

namespace ddsbot::dds {

class ExclusiveWriterWatch : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  // A restarted service passes its own name: writers of a participant of
  // that name are its dead predecessor's, still in discovery until their
  // lease runs out, not a second plant.
  ExclusiveWriterWatch(std::string partition, std::string ignored_name)
      : partition_(std::move(partition)), ignored_name_(std::move(ignored_name)) {}

  void watch(const std::string& topic_name);
  std::optional<std::string> conflict() const;
  // The other writer of the conflict has gone away (its participant left).
  bool conflict_gone() const;
  eprosima::fastdds::dds::GuardCondition& condition() { return condition_; }

  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;

 private:
  void flag(const std::string& topic, const std::string& writer);  // with mutex_ held
  void forget(const std::string& writer);                          // with mutex_ held

  std::string partition_;
  std::string ignored_name_;
  mutable std::mutex mutex_;
  std::map<std::string, std::string> names_;  // participant GUID prefix -> name
  std::set<std::string> topics_;
  // Other participants' writers in this run, by topic: discovery may well
  // report them before this participant has said what it writes.
  std::map<std::string, std::string> others_;
  std::optional<std::string> conflict_;
  std::string conflict_writer_;
  bool conflict_gone_ = false;
  eprosima::fastdds::dds::GuardCondition condition_;
};

}  // namespace ddsbot::dds
