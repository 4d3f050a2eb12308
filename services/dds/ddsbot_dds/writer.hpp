#pragma once

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>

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

  int matched_readers() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

 private:
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

}  // namespace ddsbot::dds
