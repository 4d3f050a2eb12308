// Calls one function from Fast DDS's receive thread whenever a reader it is
// set on has new data, and another when the reader matches or loses a
// writer. Fast DDS calls them with that reader's lock held, so they must not
// block on anything that a thread taking from the same reader may hold.
#pragma once

#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <functional>
#include <utility>

namespace ddsbot::dds {

class DataListener final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  DataListener(std::function<void()> on_data, std::function<void()> on_match)
      : on_data_(std::move(on_data)), on_match_(std::move(on_match)) {}

  // The listener must outlive the reader.
  void listen_to(eprosima::fastdds::dds::DataReader& reader) {
    eprosima::fastdds::dds::StatusMask mask = eprosima::fastdds::dds::StatusMask::data_available();
    mask << eprosima::fastdds::dds::StatusMask::subscription_matched();
    reader.set_listener(this, mask);
  }

  void on_data_available(eprosima::fastdds::dds::DataReader* /*reader*/) override { on_data_(); }
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader* /*reader*/,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& /*status*/) override {
    on_match_();
  }

 private:
  std::function<void()> on_data_;
  std::function<void()> on_match_;
};

}  // namespace ddsbot::dds
