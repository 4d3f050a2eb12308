// Readers of the product's topics. A capture owns one DataReader and, when
// woken by the reader thread, takes every sample it holds and writes it out:
// decoded rows (TypedCapture) or the payload bytes in hex (RawCapture).
#pragma once

#include <fastrtps/types/TypesBase.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <filesystem>
#include <string>

#include "line_file.hpp"

namespace ros2_probe {

// Registers the type (once per participant and type name), creates the topic
// and a reader on it; nullptr on failure.
eprosima::fastdds::dds::DataReader* create_reader(
    eprosima::fastdds::dds::DomainParticipant* participant,
    eprosima::fastdds::dds::Subscriber* subscriber, eprosima::fastdds::dds::TypeSupport type,
    const std::string& topic_name, const eprosima::fastdds::dds::DataReaderQos& qos);

class Capture {
 public:
  virtual ~Capture() = default;
  eprosima::fastdds::dds::DataReader* reader() const { return reader_; }
  // Samples with valid data taken so far.
  std::size_t sample_count() const { return sample_count_.load(); }
  // Takes every sample the reader holds. Reader thread only.
  virtual void take_all() = 0;

 protected:
  explicit Capture(eprosima::fastdds::dds::DataReader* reader) : reader_(reader) {}
  void count_sample() { sample_count_.fetch_add(1); }

 private:
  eprosima::fastdds::dds::DataReader* reader_;
  std::atomic<std::size_t> sample_count_{0};
};

// Writes one sample as zero or more rows of its CSV.
template <typename Message>
using RowWriter = void (*)(const Message& message, const eprosima::fastdds::dds::SampleInfo& info,
                           std::int64_t arrival_ns, LineFile& csv);

template <typename Message>
class TypedCapture final : public Capture {
 public:
  TypedCapture(eprosima::fastdds::dds::DataReader* reader, const std::filesystem::path& csv_path,
               const std::string& csv_header, RowWriter<Message> write_rows)
      : Capture(reader), csv_(csv_path, csv_header), write_rows_(write_rows) {}

  void take_all() override {
    Message message;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader()->take_next_sample(&message, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) {
        continue;  // an instance state change, no sample
      }
      write_rows_(message, info, realtime_now_ns(), csv_);
      count_sample();
    }
  }

 private:
  LineFile csv_;
  RowWriter<Message> write_rows_;
};

// Keeps the first keep_count payloads, one hex line each; later samples are
// still taken (so that the reader does not keep waking the thread) and dropped.
class RawCapture final : public Capture {
 public:
  RawCapture(eprosima::fastdds::dds::DataReader* reader, const std::filesystem::path& hex_path,
             std::uint32_t keep_count);
  void take_all() override;

 private:
  LineFile hex_lines_;
  std::uint32_t keep_count_;
};

}  // namespace ros2_probe
