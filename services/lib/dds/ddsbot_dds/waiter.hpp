// A WaitSet that always includes the shutdown guard.
#pragma once

#include <chrono>
#include <fastdds/dds/core/condition/WaitSet.hpp>

#include "ddsbot_dds/shutdown_signal.hpp"

namespace ddsbot::dds {

enum class WaitResult { triggered, timeout, stop };

class Waiter {
 public:
  explicit Waiter(ShutdownSignal& shutdown);
  ~Waiter();
  Waiter(const Waiter&) = delete;
  Waiter& operator=(const Waiter&) = delete;

  void attach(eprosima::fastdds::dds::Condition& condition);
  void detach(eprosima::fastdds::dds::Condition& condition);
  WaitResult wait(std::chrono::nanoseconds timeout);

 private:
  ShutdownSignal& shutdown_;
  eprosima::fastdds::dds::WaitSet wait_set_;
};

}  // namespace ddsbot::dds
