// A DomainParticipant with one publisher and one subscriber, handing out typed
// writers and readers. Its destructor deletes every entity it created.
//
// Every endpoint joins the DDS partition of the participant's run: graphs on
// one domain never see each other. Topics that must have a single writer in a
// graph (wheel state, ground truth) are watched: a writer of one of them in
// another participant of the same partition is a second plant or gateway, and
// conflict() says so. Topics only the graph's own writer may write (the wheel
// commands) are guarded: another writer is a conflict too, and its samples are
// dropped (WriterWatch).
#pragma once

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "ddsbot_dds/qos.hpp"
#include "ddsbot_dds/reader.hpp"
#include "ddsbot_dds/writer.hpp"

namespace ddsbot::dds {

class WriterWatch;

// Whether a topic may have other writers in the same run.
enum class Writers { shared, exclusive };

class Participant {
 public:
  // `partition`: the run's partition name, "" for the default partition.
  // `restarted`: a service started again, whose dead predecessor (of the same
  // name) may still seem to write its exclusive topics for a while.
  // Throws std::runtime_error if Fast DDS refuses (start-up only).
  Participant(int domain_id, const std::string& name, const std::string& partition,
              bool restarted = false, const Network& network = {});
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  template <typename PubSubType>
  Writer<PubSubType> make_writer(const std::string& topic_name, Channel channel,
                                 Writers writers = Writers::shared) {
    if (writers == Writers::exclusive) watch_exclusive(topic_name);
    auto* writer =
        publisher_->create_datawriter(topic<PubSubType>(topic_name), writer_qos(channel));
    check(writer, "writer", topic_name);
    return Writer<PubSubType>(writer);
  }

  template <typename PubSubType>
  Reader<PubSubType> make_reader(const std::string& topic_name, Channel channel) {
    auto* reader =
        subscriber_->create_datareader(topic<PubSubType>(topic_name), reader_qos(channel));
    check(reader, "reader", topic_name);
    return Reader<PubSubType>(reader);
  }
  // A reader of a topic only the participants named in `writers` may write
  // in this run: another writer is a conflict(), and its samples are dropped.
  template <typename PubSubType>
  Reader<PubSubType> make_guarded_reader(const std::string& topic_name, Channel channel,
                                         std::set<std::string> writers) {
    auto admits = guard(topic_name, std::move(writers));
    auto* reader =
        subscriber_->create_datareader(topic<PubSubType>(topic_name), reader_qos(channel));
    check(reader, "reader", topic_name);
    return Reader<PubSubType>(reader, std::move(admits));
  }

  // Deletes a reader that is no longer needed, so its samples stop coming.
  template <typename PubSubType>
  void remove(Reader<PubSubType>& reader) {
    if (reader.entity() != nullptr) subscriber_->delete_datareader(reader.entity());
    reader = Reader<PubSubType>();
  }

  // Waits, at most `timeout` in all, until every reader matched to this
  // participant's writers has acknowledged every sample written so far.
  // A process that exits at once takes with it the only copy of samples
  // still to be re-sent (a datagram lost under load): this is said before
  // it goes. False if some reader had not acknowledged in time.
  bool deliver_written(std::chrono::milliseconds timeout);

  int domain_id() const { return domain_id_; }
  const std::string& partition() const { return partition_; }
  // Set once another participant of this run writes one of our exclusive topics.
  std::optional<std::string> conflict() const;
  bool conflict_gone() const;
  // Triggers when conflict() becomes set, for use in a Waiter.
  eprosima::fastdds::dds::GuardCondition& conflict_condition();

 private:
  template <typename PubSubType>
  eprosima::fastdds::dds::Topic* topic(const std::string& name) {
    auto found = topics_.find(name);
    if (found != topics_.end()) return found->second;
    eprosima::fastdds::dds::TypeSupport type(new PubSubType());
    return create_topic(name, type);
  }
  eprosima::fastdds::dds::Topic* create_topic(const std::string& name,
                                              const eprosima::fastdds::dds::TypeSupport& type);
  void watch_exclusive(const std::string& topic_name);
  ReaderAdmits guard(const std::string& topic_name, std::set<std::string> writers);
  static void check(const void* entity, const char* what, const std::string& topic_name);

  int domain_id_;
  std::string partition_;
  std::unique_ptr<WriterWatch> watch_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

}  // namespace ddsbot::dds
