#include "ddsbot_dds/participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "ddsbot_dds/writer_watch.hpp"

namespace ddsbot::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

// DDSBOT_FASTDDS_LOG=warning prints Fast DDS's own warnings, which name the
// transport's faults (a port not healthy, a lock that timed out). Off by
// default: each start prints some that are harmless.
constexpr const char* kFastDdsLogVariable = "DDSBOT_FASTDDS_LOG";

void apply_fastdds_log_level() {
  const char* level = std::getenv(kFastDdsLogVariable);
  if (level == nullptr || std::string_view(level) == "error") return;  // Fast DDS's own default
  if (std::string_view(level) == "warning") {
    fdds::Log::SetVerbosity(fdds::Log::Warning);
  } else {
    std::fprintf(stderr, "%s=%s: expected warning or error; Fast DDS logs its errors only\n",
                 kFastDdsLogVariable, level);
  }
}

}  // namespace

Participant::Participant(int domain_id, const std::string& name, const std::string& partition,
                         bool restarted, const Network& network)
    : domain_id_(domain_id),
      partition_(partition),
      watch_(std::make_unique<WriterWatch>(partition, restarted ? name : "")) {
  apply_fastdds_log_level();
  // The listener only hears discovery; every data event goes to WaitSets.
  participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<fdds::DomainId_t>(domain_id), participant_qos(name, network), watch_.get(),
      fdds::StatusMask::none());
  if (participant_ == nullptr) {
    throw std::runtime_error("cannot create a DDS participant on domain " +
                             std::to_string(domain_id));
  }
  watch_->set_own(participant_->guid().guidPrefix);
  fdds::PublisherQos publisher_qos = fdds::PUBLISHER_QOS_DEFAULT;
  fdds::SubscriberQos subscriber_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
  if (!partition.empty()) {
    publisher_qos.partition().push_back(partition.c_str());
    subscriber_qos.partition().push_back(partition.c_str());
  }
  publisher_ = participant_->create_publisher(publisher_qos);
  subscriber_ = participant_->create_subscriber(subscriber_qos);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw std::runtime_error("cannot create a DDS publisher or subscriber");
  }
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->set_listener(nullptr);
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

bool Participant::deliver_written(std::chrono::milliseconds timeout) {
  return publisher_->wait_for_acknowledgments(to_duration(timeout)) ==
         eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
}

void Participant::watch_exclusive(const std::string& topic_name) { watch_->watch(topic_name); }

ReaderAdmits Participant::guard(const std::string& topic_name, std::set<std::string> writers) {
  watch_->guard(topic_name, std::move(writers));
  WriterWatch* watch = watch_.get();
  return [watch, topic_name](const fdds::InstanceHandle_t& writer) {
    return watch->admits(topic_name, eprosima::fastrtps::rtps::iHandle2GUID(writer));
  };
}

std::optional<std::string> Participant::conflict() const { return watch_->conflict(); }

bool Participant::conflict_gone() const { return watch_->conflict_gone(); }

fdds::GuardCondition& Participant::conflict_condition() { return watch_->condition(); }

fdds::Topic* Participant::create_topic(const std::string& name, const fdds::TypeSupport& type) {
  const std::string& type_name = type.get_type_name();
  if (participant_->find_type(type_name).empty()) {
    // No XTypes information in discovery: our types have no TypeObject
    // (fastddsgen without -typeobject), every reader is built from the same
    // IDL, and looking one up builds Fast DDS's TypeObjectFactory, all its
    // builtin annotation types, in every process at start
    // (docs/performance.md, The start and end of a run).
    type->auto_fill_type_information(false);
    type->auto_fill_type_object(false);
    type.register_type(participant_);
  }
  fdds::Topic* topic = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  check(topic, "topic", name);
  topics_.emplace(name, topic);
  return topic;
}

void Participant::check(const void* entity, const char* what, const std::string& topic_name) {
  if (entity == nullptr) {
    throw std::runtime_error(std::string("cannot create DDS ") + what + " for topic " + topic_name);
  }
}

}  // namespace ddsbot::dds
