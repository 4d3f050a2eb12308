#pragma once

#include <chrono>
#include <fastdds/dds/publisher/DataWriter.hpp>

#include "ddsbot_dds/duration.hpp"
#include "ddsbot_dds/writer_id.hpp"

namespace ddsbot::dds {

// A typed handle; the Participant that made it owns the entity.
template <typename PubSubType>
class Writer {
 public:
  using Sample = typename PubSubType::type;

  Writer() = default;
  explicit Writer(eprosima::fastdds::dds::DataWriter* writer) : writer_(writer) {}

  // False if the middleware refused the sample (the caller throttles its log).
  bool write(Sample& sample) { return writer_ != nullptr && writer_->write(&sample); }

  // The number its readers know it by (dds::writer_id); 0 for no writer.
  std::uint64_t id() const { return writer_ == nullptr ? 0 : writer_id(writer_->get_instance_handle()); }

  // How many readers it has matched now.
  int matched_readers() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    if (writer_ == nullptr || writer_->get_publication_matched_status(status) != ReturnCode::RETCODE_OK) return 0;
    return status.current_count;
  }

  // Blocks until every matched reader has acknowledged every sample, or the
  // timeout passes; false on timeout. For a writer about to go away.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    return writer_ != nullptr &&
           writer_->wait_for_acknowledgments(to_duration(timeout)) == ReturnCode::RETCODE_OK;
  }

 private:
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

}  // namespace ddsbot::dds
