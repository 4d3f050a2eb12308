// The one thread that takes samples: it waits on every capture's
// DATA_AVAILABLE condition and drains them all, so files are written in
// arrival order and no Fast DDS listener thread does file I/O.
#pragma once

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <thread>
#include <vector>

#include "captures.hpp"

namespace ros2_probe {

class ReaderThread {
 public:
  explicit ReaderThread(std::vector<Capture*> captures);
  ~ReaderThread();
  ReaderThread(const ReaderThread&) = delete;
  ReaderThread& operator=(const ReaderThread&) = delete;

  // Wakes the thread, which drains once more and ends; joins it.
  void stop();

 private:
  void run();
  void drain_all();

  std::vector<Capture*> captures_;
  eprosima::fastdds::dds::WaitSet wait_set_;
  eprosima::fastdds::dds::GuardCondition stop_condition_;
  std::thread thread_;
};

}  // namespace ros2_probe
