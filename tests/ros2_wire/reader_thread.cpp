#include "reader_thread.hpp"

#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <utility>

namespace ros2_probe {
namespace dds = eprosima::fastdds::dds;

ReaderThread::ReaderThread(std::vector<Capture*> captures) : captures_(std::move(captures)) {
  for (Capture* capture : captures_) {
    dds::StatusCondition& condition = capture->reader()->get_statuscondition();
    condition.set_enabled_statuses(dds::StatusMask::data_available());
    wait_set_.attach_condition(condition);
  }
  wait_set_.attach_condition(stop_condition_);
  thread_ = std::thread([this] { run(); });
}

ReaderThread::~ReaderThread() { stop(); }

void ReaderThread::stop() {
  if (thread_.joinable()) {
    stop_condition_.set_trigger_value(true);
    thread_.join();
  }
}

void ReaderThread::run() {
  // A bounded wait, so that a missed wake-up costs at most this delay.
  const eprosima::fastrtps::Duration_t wait_limit(0, 200'000'000);
  dds::ConditionSeq active;
  while (!stop_condition_.get_trigger_value()) {
    wait_set_.wait(active, wait_limit);
    drain_all();
  }
  drain_all();
}

void ReaderThread::drain_all() {
  for (Capture* capture : captures_) {
    capture->take_all();
  }
}

}  // namespace ros2_probe
