// ddsbot-outside-client: what a program outside the graph writes to read one
// wheel-state topic of a running ddsbot graph. It knows the graph only
// through the types generated from idl/ and uses the default QoS everywhere,
// save the run's partition on its Subscriber. The defaults are Fast DDS's as
// the shipped profile sets them: the graph's transport and discovery for the
// participant, and data sharing off for readers and writers:
//
//   FASTRTPS_DEFAULT_PROFILES_FILE=config/fastdds_client.xml ddsbot-outside-client
//       --domain 17 --partition ddsbot-run-<id> --count 10
//
// Prints each sample's sequence number and stamp; exits 0 after --count
// samples, 1 if they did not all come within --timeout-s, 2 on bad arguments.
//
// --drive VOLTS makes it the stranger of the DDS Security issue: it answers
// each wheel state with its own WheelCommand of VOLTS on that wheel's command
// topic, its Publisher in --writer-partition (default: --partition; a
// wildcard such as "ddsbot-run-*" reaches every run). With --blind-every-ms
// N it also writes one every N ms from the start, whether it reads anything
// or not (a stranger that cannot see the graph still tries to drive it).
//
// The default DataReader is best-effort and volatile, which matches the
// graph's reliable, transient-local writers (a reader may ask for less than
// a writer offers), and keeps only the newest sample: a slow reader skips
// samples rather than queueing them, so the sequence numbers increase but
// may have gaps.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <string>

#include "msg/Wheel.h"
#include "msg/WheelPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

struct Options {
  int domain = 0;
  std::string partition;  // empty: the default partition
  std::string topic = "ddsbot/wheel/left/state";
  long count = 10;
  double timeout_s = 10.0;
  bool drive = false;
  double drive_v = 0.0;
  std::string writer_partition;  // --drive: empty means --partition
  double blind_period_s = 0.0;   // --blind-every-ms / 1000; 0: only answers
};

int usage(const char* program) {
  std::fprintf(stderr,
               "usage: %s [--domain N] [--partition NAME] [--topic NAME] [--count K] "
               "[--timeout-s T] [--drive VOLTS [--writer-partition NAME] [--blind-every-ms N]]\n"
               "reads K WheelState samples of a running ddsbot graph; the partition is "
               "ddsbot-run-<id>, from the launcher's first line\n",
               program);
  return 2;
}

bool parse(int argc, char** argv, Options& options) {
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) return false;
    const char* value = argv[++i];
    char* end = nullptr;
    if (flag == "--domain") {
      options.domain = static_cast<int>(std::strtol(value, &end, 10));
    } else if (flag == "--count") {
      options.count = std::strtol(value, &end, 10);
    } else if (flag == "--timeout-s") {
      options.timeout_s = std::strtod(value, &end);
    } else if (flag == "--partition") {
      options.partition = value;
      continue;
    } else if (flag == "--topic") {
      options.topic = value;
      continue;
    } else if (flag == "--drive") {
      options.drive = true;
      options.drive_v = std::strtod(value, &end);
    } else if (flag == "--blind-every-ms") {
      options.blind_period_s = std::strtod(value, &end) / 1000.0;
    } else if (flag == "--writer-partition") {
      options.writer_partition = value;
      continue;
    } else {
      return false;
    }
    if (end == value || *end != '\0') return false;
  }
  return options.domain >= 0 && options.count > 0 && options.timeout_s > 0;
}

// The command topic of the wheel whose state topic is `state_topic`.
std::string command_topic(const std::string& state_topic) {
  const std::size_t at = state_topic.rfind("/state");
  return state_topic.substr(0, at) + "/command";
}

// Takes samples until `count` arrived or the deadline passed; returns how many.
// With `make_command`, answers each with a WheelCommand of `volts`, on the
// writer it makes once the first state came (so that it has read the graph
// before the graph can see it write).
long read_samples(fdds::DataReader& reader, long count, double timeout_s,
                  const std::function<fdds::DataWriter*()>& make_command = {}, double volts = 0.0,
                  double blind_period_s = 0.0) {
  fdds::DataWriter* command = nullptr;
  std::uint64_t blind_seq = 0;
  const auto start = std::chrono::steady_clock::now();
  if (make_command && blind_period_s > 0) command = make_command();
  fdds::WaitSet waitset;
  reader.get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
  waitset.attach_condition(reader.get_statuscondition());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  long received = 0;
  while (received < count) {
    const double left_s =
        std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left_s <= 0) break;
    if (command != nullptr && blind_period_s > 0) {
      const double since_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      while (static_cast<double>(blind_seq) * blind_period_s <= since_s) {
        ddsbot::msg::WheelCommand blind;
        blind.header().seq(blind_seq);
        blind.header().stamp_ns(static_cast<std::int64_t>(static_cast<double>(blind_seq) * 1e7));
        blind.state_seq(blind_seq);
        blind.voltage_v(volts);
        command->write(&blind);
        ++blind_seq;
      }
    }
    const double slice_s = blind_period_s > 0 ? std::min(left_s, blind_period_s) : left_s;
    fdds::ConditionSeq triggered;
    const double whole_s = std::floor(slice_s);
    waitset.wait(triggered,
                 eprosima::fastrtps::Duration_t(static_cast<int32_t>(whole_s),
                                                static_cast<uint32_t>((slice_s - whole_s) * 1e9)));
    ddsbot::msg::WheelState state;
    fdds::SampleInfo info;
    while (received < count && reader.take_next_sample(&state, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::printf("seq=%llu stamp_ns=%lld\n", static_cast<unsigned long long>(state.header().seq()),
                  static_cast<long long>(state.header().stamp_ns()));
      std::fflush(stdout);
      ++received;
      if (make_command && command == nullptr) command = make_command();
      if (command != nullptr) {
        ddsbot::msg::WheelCommand answer;
        answer.header().seq(state.header().seq());
        answer.header().stamp_ns(state.header().stamp_ns());
        answer.state_seq(state.header().seq());
        answer.voltage_v(volts);
        command->write(&answer);
      }
    }
  }
  return received;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (!parse(argc, argv, options)) return usage(argv[0]);

  // PARTICIPANT_QOS_DEFAULT: the default profile of FASTRTPS_DEFAULT_PROFILES_FILE applies.
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* participant = factory->create_participant(
      static_cast<fdds::DomainId_t>(options.domain), fdds::PARTICIPANT_QOS_DEFAULT);
  if (participant == nullptr) {
    std::fprintf(stderr, "cannot create a participant on domain %d\n", options.domain);
    return 1;
  }

  // The type's registered name, ddsbot::msg::WheelState, must be the graph's: it is,
  // since both come from idl/Wheel.idl.
  fdds::TypeSupport type(new ddsbot::msg::WheelStatePubSubType());
  type.register_type(participant);
  fdds::Topic* topic =
      participant->create_topic(options.topic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);

  // The one setting of our own: the run's partition. Without it the reader is in
  // the default partition and matches no writer of a launched graph.
  fdds::SubscriberQos subscriber_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
  if (!options.partition.empty()) subscriber_qos.partition().push_back(options.partition.c_str());
  fdds::Subscriber* subscriber = participant->create_subscriber(subscriber_qos);
  fdds::DataReader* reader =
      subscriber == nullptr || topic == nullptr
          ? nullptr
          : subscriber->create_datareader(topic, fdds::DATAREADER_QOS_DEFAULT);

  std::function<fdds::DataWriter*()> make_command;
  if (options.drive) {
    make_command = [&]() -> fdds::DataWriter* {
      fdds::TypeSupport command_type(new ddsbot::msg::WheelCommandPubSubType());
      command_type.register_type(participant);
      fdds::Topic* command_topic_entity = participant->create_topic(
          command_topic(options.topic), command_type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
      fdds::PublisherQos publisher_qos = fdds::PUBLISHER_QOS_DEFAULT;
      const std::string& writer_partition =
          options.writer_partition.empty() ? options.partition : options.writer_partition;
      if (!writer_partition.empty()) publisher_qos.partition().push_back(writer_partition.c_str());
      fdds::Publisher* publisher = participant->create_publisher(publisher_qos);
      if (publisher == nullptr || command_topic_entity == nullptr) return nullptr;
      return publisher->create_datawriter(command_topic_entity, fdds::DATAWRITER_QOS_DEFAULT);
    };
  }

  long received = 0;
  if (reader != nullptr) {
    received = read_samples(*reader, options.count, options.timeout_s, make_command, options.drive_v,
                            options.blind_period_s);
  }

  participant->delete_contained_entities();
  factory->delete_participant(participant);

  if (reader == nullptr) {
    std::fprintf(stderr, "cannot create a reader for %s\n", options.topic.c_str());
    return 1;
  }
  if (received < options.count) {
    std::fprintf(stderr, "timeout: %ld of %ld samples of %s within %g s\n", received, options.count,
                 options.topic.c_str(), options.timeout_s);
    return 1;
  }
  std::fprintf(stderr, "received %ld samples of %s\n", received, options.topic.c_str());
  return 0;
}
