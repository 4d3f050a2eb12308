// Calls one function from Fast DDS's receive thread whenever a reader it is
// set on has new data. Fast DDS calls it with that reader's lock held, so the
// function must not block on anything that a thread taking from the same
// reader may hold.
#pragma once

#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <functional>
#include <utility>

namespace ddsbot::dds {

class DataListener final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  explicit DataListener(std::function<void()> on_data) : on_data_(std::move(on_data)) {}

  // The listener must outlive the reader.
  void listen_to(eprosima::fastdds::dds::DataReader& reader) {
    reader.set_listener(this, eprosima::fastdds::dds::StatusMask::data_available());
  }

  void on_data_available(eprosima::fastdds::dds::DataReader* /*reader*/) override { on_data_(); }

 private:
  std::function<void()> on_data_;
};

}  // namespace ddsbot::dds
