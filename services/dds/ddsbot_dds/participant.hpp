// A DomainParticipant with one publisher and one subscriber, handing out typed
// writers and readers. Its destructor deletes every entity it created.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <string>

#include "ddsbot_dds/qos.hpp"
#include "ddsbot_dds/reader.hpp"
#include "ddsbot_dds/writer.hpp"

namespace ddsbot::dds {

class Participant {
 public:
  // Throws std::runtime_error if Fast DDS refuses (start-up only).
  Participant(int domain_id, const std::string& name);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  template <typename PubSubType>
  Writer<PubSubType> make_writer(const std::string& topic_name, Channel channel) {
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

  int domain_id() const { return domain_id_; }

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
  static void check(const void* entity, const char* what, const std::string& topic_name);

  int domain_id_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

}  // namespace ddsbot::dds
