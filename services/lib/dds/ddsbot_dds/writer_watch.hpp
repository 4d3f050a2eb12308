// Discovery-time checks on who else writes this participant's topics in its
// run. Two kinds:
// - exclusive topics (we write them; wheel state, ground truth): any other
//   writer in the run is a second plant or gateway;
// - guarded topics (we read them; the wheel commands): only the graph's own
//   writer of it may write, named by its participant's name. Any other writer
//   fails the run, naming it, and its samples are dropped (admits()).
// It listens to the participant's discovery, so it costs nothing per sample
// beyond one lookup per new writer (Reader caches the answer).
//
// Without DDS Security a name is what a participant says it is: this catches
// a stranger, a stray tool or a second graph's controller, not an impostor
// that takes a service's name on purpose; dds.security does (docs/security.md).
#pragma once

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/common/Guid.h>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace ddsbot::dds {

class WriterWatch : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  // A restarted service passes its own name: writers of a participant of
  // that name are its dead predecessor's, still in discovery until their
  // lease runs out, not a second plant.
  WriterWatch(std::string partition, std::string ignored_name)
      : partition_(std::move(partition)), ignored_name_(std::move(ignored_name)) {}

  // This participant's own prefix: its own writers are never others.
  void set_own(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);
  void watch(const std::string& topic_name);
  // Only participants named in `writers` may write `topic_name` in this run.
  void guard(const std::string& topic_name, std::set<std::string> writers);
  // Whether a sample of a guarded topic from `writer` is to be used: its
  // participant is one `guard` named (or this one). A writer whose
  // participant was never discovered is not admitted; Fast DDS reports a
  // participant before it matches any of its endpoints.
  bool admits(const std::string& topic_name, const eprosima::fastrtps::rtps::GUID_t& writer);

  std::optional<std::string> conflict() const;
  // The other writer of the conflict has gone away (its participant left).
  bool conflict_gone() const;
  eprosima::fastdds::dds::GuardCondition& condition() { return condition_; }

  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;

 private:
  struct OtherWriter {
    std::string guid;
    std::optional<std::string> participant;  // its participant's name, if discovered
  };
  void check(const std::string& topic, const OtherWriter& writer);  // with mutex_ held
  void flag(std::string why, const std::string& writer);            // with mutex_ held
  void forget(const std::string& writer);                           // with mutex_ held
  bool in_run(const std::vector<std::string>& partitions) const;

  std::string partition_;
  std::string ignored_name_;
  mutable std::mutex mutex_;
  eprosima::fastrtps::rtps::GuidPrefix_t own_prefix_ = eprosima::fastrtps::rtps::c_GuidPrefix_Unknown;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, std::string> names_;  // participant -> name
  std::set<std::string> exclusive_;
  std::map<std::string, std::set<std::string>> guarded_;  // topic -> its writers' names
  // Other participants' writers in this run, by topic: discovery may well
  // report them before this participant has said what it reads and writes.
  std::multimap<std::string, OtherWriter> others_;
  std::optional<std::string> conflict_;
  std::string conflict_writer_;
  bool conflict_gone_ = false;
  eprosima::fastdds::dds::GuardCondition condition_;
};

}  // namespace ddsbot::dds
