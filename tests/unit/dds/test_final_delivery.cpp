// A participant about to go away says its last samples first: on a path that
// loses a datagram, only the writer can re-send it, and a process that exits
// at once takes it along (a recording then lacks odometry's last estimates).
//
// The reader here listens through a transport that drops the first arrival
// of every user sample, as a full socket buffer would under load: each
// sample can only reach it by the writer's re-send, which takes a heartbeat
// and a negative acknowledgment, so it needs deliver_written().
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "ddsbot_dds/participant.hpp"
#include "ddsbot_dds/qos.hpp"
#include "msg/WheelPubSubTypes.h"

namespace ddsbot::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace frtps = eprosima::fastrtps::rtps;
using eprosima::fastdds::rtps::ChainingTransport;
using eprosima::fastdds::rtps::ChainingTransportDescriptor;
using eprosima::fastdds::rtps::TransportReceiverInterface;

constexpr int kDomain = 199;
constexpr const char* kPartition = "final-delivery";
constexpr const char* kTopic = "ddsbot/test/final_delivery";

// The sequence numbers of the user DATA submessages in one RTPS message
// (RTPS 2.3, 8.3.3 and 8.3.7.2): a 20-byte header, then submessages of
// {id, flags, length} and a body; DATA (0x15) has extraFlags (2),
// octetsToInlineQos (2), readerId (4), writerId (4), writerSN (high int32,
// low uint32). Built-in writers (discovery) have an entity kind with the
// 0xC0 bits set; they pass untouched.
std::set<std::int64_t> user_data_sequences(const std::uint8_t* data, std::uint32_t size) {
  std::set<std::int64_t> found;
  std::uint32_t at = 20;
  while (at + 4 <= size) {
    const std::uint8_t id = data[at];
    const bool little = (data[at + 1] & 0x01) != 0;
    const auto u16 = [&](std::uint32_t p) {
      return little ? std::uint32_t(data[p] | data[p + 1] << 8) : std::uint32_t(data[p] << 8 | data[p + 1]);
    };
    const auto u32 = [&](std::uint32_t p) {
      return little ? (u16(p) | u16(p + 2) << 16) : (u16(p) << 16 | u16(p + 2));
    };
    std::uint32_t length = u16(at + 2);
    const std::uint32_t body = at + 4;
    if (length == 0) length = size - body;  // the last submessage may say 0
    if (id == 0x15 && body + 20 <= size) {
      const std::uint8_t writer_kind = data[body + 11];
      if ((writer_kind & 0xC0) != 0xC0) {
        found.insert(std::int64_t(std::int32_t(u32(body + 12))) << 32 | u32(body + 16));
      }
    }
    at = body + length;
  }
  return found;
}

class DropFirstArrival final : public ChainingTransport {
 public:
  explicit DropFirstArrival(const ChainingTransportDescriptor& descriptor, std::mutex& mutex,
                            std::set<std::int64_t>& seen, int& dropped)
      : ChainingTransport(descriptor),
        mutex_(mutex),
        seen_(seen),
        dropped_(dropped) {}

  eprosima::fastdds::rtps::TransportDescriptorInterface* get_configuration() override {
    return low_level_transport_->get_configuration();
  }

  bool send(frtps::SenderResource* low, const frtps::octet* buffer, std::uint32_t size,
            frtps::LocatorsIterator* begin, frtps::LocatorsIterator* end,
            const std::chrono::steady_clock::time_point& timeout) override {
    return low->send(buffer, size, begin, end, timeout);
  }

  void receive(TransportReceiverInterface* next, const frtps::octet* buffer, std::uint32_t size,
               const frtps::Locator_t& local, const frtps::Locator_t& remote) override {
    const std::set<std::int64_t> sequences = user_data_sequences(buffer, size);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      bool first = false;
      for (std::int64_t seq : sequences) first = seen_.insert(seq).second || first;
      if (first) {
        ++dropped_;
        return;
      }
    }
    next->OnDataReceived(buffer, size, local, remote);
  }

 private:
  std::mutex& mutex_;
  std::set<std::int64_t>& seen_;
  int& dropped_;
};

struct DropFirstArrivalDescriptor final : ChainingTransportDescriptor {
  DropFirstArrivalDescriptor(std::shared_ptr<TransportDescriptorInterface> low, std::mutex& m,
                             std::set<std::int64_t>& s, int& d)
      : ChainingTransportDescriptor(std::move(low)), mutex(m), seen(s), dropped(d) {}
  eprosima::fastdds::rtps::TransportInterface* create_transport() const override {
    return new DropFirstArrival(*this, mutex, seen, dropped);
  }
  std::mutex& mutex;
  std::set<std::int64_t>& seen;
  int& dropped;
};

// A plain Fast DDS reader of kTopic behind the lossy transport.
class LossyReader {
 public:
  LossyReader() {
    fdds::DomainParticipantQos qos = participant_qos("lossy_reader", Network{});
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.emplace_back("127.0.0.1");
    qos.transport().use_builtin_transports = false;
    qos.transport().user_transports.clear();
    qos.transport().user_transports.push_back(
        std::make_shared<DropFirstArrivalDescriptor>(udp, mutex_, seen_, dropped_));
    participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(kDomain, qos);
    fdds::SubscriberQos subscriber_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
    subscriber_qos.partition().push_back(kPartition);
    auto* subscriber = participant_->create_subscriber(subscriber_qos);
    fdds::TypeSupport type(new msg::WheelCommandPubSubType());
    type.register_type(participant_);
    auto* topic = participant_->create_topic(kTopic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    reader_ = subscriber->create_datareader(topic, reader_qos(Channel::stream));
  }
  ~LossyReader() {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  std::vector<std::uint64_t> take_seqs() {
    std::vector<std::uint64_t> seqs;
    msg::WheelCommand command;
    fdds::SampleInfo info;
    while (reader_->take_next_sample(&command, &info) == ReturnCode::RETCODE_OK) {
      if (info.valid_data) seqs.push_back(command.header().seq());
    }
    return seqs;
  }
  int dropped() {
    std::lock_guard<std::mutex> lock(mutex_);
    return dropped_;
  }

 private:
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
  std::mutex mutex_;
  std::set<std::int64_t> seen_;
  int dropped_ = 0;
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::DataReader* reader_ = nullptr;
};

TEST(FinalDelivery, ALostLastSampleIsResentBeforeTheParticipantGoes) {
  // Both ends are in this process: without this, Fast DDS would hand the
  // samples over in memory, past every transport.
  eprosima::fastrtps::LibrarySettingsAttributes library;
  library.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
  LossyReader reader;
  std::optional<Participant> participant;
  participant.emplace(kDomain, "final_writer", kPartition);
  auto writer = participant->make_writer<msg::WheelCommandPubSubType>(kTopic, Channel::stream);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (writer.matched_readers() == 0 && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // discovery has no event here
  }
  ASSERT_EQ(writer.matched_readers(), 1);
  for (std::uint64_t seq = 0; seq < 3; ++seq) {
    msg::WheelCommand command;
    command.header().seq(seq);
    ASSERT_TRUE(writer.write(command));
  }
  EXPECT_TRUE(participant->deliver_written(std::chrono::seconds(10)));
  participant.reset();
  // Every first arrival was dropped, and still each sample came, by a re-send.
  EXPECT_GE(reader.dropped(), 1);
  EXPECT_EQ(reader.take_seqs(), (std::vector<std::uint64_t>{0, 1, 2}));
}

}  // namespace
}  // namespace ddsbot::dds
