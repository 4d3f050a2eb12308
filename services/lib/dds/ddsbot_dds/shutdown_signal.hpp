// SIGINT/SIGTERM handling that DDS waits can see. Construct it first thing in
// main, before any thread exists: it blocks the signals in every thread, and one
// thread of its own takes them with sigwait() and triggers the guard. That way no
// DDS call ever runs inside a signal handler.
#pragma once

#include <atomic>
#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <thread>

namespace ddsbot::dds {

class ShutdownSignal {
 public:
  ShutdownSignal();
  ~ShutdownSignal();
  ShutdownSignal(const ShutdownSignal&) = delete;
  ShutdownSignal& operator=(const ShutdownSignal&) = delete;

  bool requested() const { return requested_.load(); }
  int signal_number() const { return signal_.load(); }
  // Asks for a stop from inside the program (for example, the run is over).
  void request();
  eprosima::fastdds::dds::GuardCondition& guard() { return guard_; }

 private:
  std::atomic<bool> requested_{false};
  std::atomic<int> signal_{0};
  eprosima::fastdds::dds::GuardCondition guard_;
  std::thread watcher_;
};

}  // namespace ddsbot::dds
