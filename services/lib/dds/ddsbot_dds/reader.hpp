#pragma once

#include <cstdint>
#include <functional>
#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "ddsbot_dds/writer_id.hpp"

namespace ddsbot::dds {

// Whether a writer's samples are to be used.
using ReaderAdmits = std::function<bool(const eprosima::fastdds::dds::InstanceHandle_t& writer)>;

// A typed handle; the Participant that made it owns the entity. Its condition
// triggers when data is available, for use in a Waiter.
template <typename PubSubType>
class Reader {
 public:
  using Sample = typename PubSubType::type;

  Reader() = default;
  // `admits`, if given, says whether a writer's samples are to be used (a
  // guarded topic, see WriterWatch); the others are dropped unseen.
  explicit Reader(eprosima::fastdds::dds::DataReader* reader, ReaderAdmits admits = {})
      : reader_(reader), admits_(std::move(admits)) {
    reader_->get_statuscondition().set_enabled_statuses(
        eprosima::fastdds::dds::StatusMask::data_available());
  }

  // Takes the next valid sample; false when there is none left (or no reader).
  // If asked, also tells when the writer wrote it (wall clock, ns since the
  // epoch), and which writer it was (a number that differs between writers).
  bool take(Sample& sample, std::int64_t* written_ns = nullptr, std::uint64_t* writer = nullptr) {
    if (reader_ == nullptr) return false;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&sample, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data || !admitted(info.publication_handle)) continue;
      if (written_ns != nullptr) *written_ns = info.source_timestamp.to_ns();
      if (writer != nullptr) *writer = writer_id(info.publication_handle);
      return true;
    }
    return false;
  }

  // Only for a reader that exists (made by a Participant).
  eprosima::fastdds::dds::StatusCondition& condition() { return reader_->get_statuscondition(); }
  eprosima::fastdds::dds::DataReader* entity() const { return reader_; }

 private:
  // One writer feeds a guarded topic: the answer for the last one is kept.
  bool admitted(const eprosima::fastdds::dds::InstanceHandle_t& writer) {
    if (!admits_ || writer == last_admitted_) return true;
    if (!admits_(writer)) return false;
    last_admitted_ = writer;
    return true;
  }
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  ReaderAdmits admits_;
  eprosima::fastdds::dds::InstanceHandle_t last_admitted_;
};

}  // namespace ddsbot::dds
