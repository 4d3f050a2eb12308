// Runs a node's reaction in Fast DDS's receive thread, as a sample arrives,
// instead of waking the service's own thread for it: handing a sample to the
// service's thread would cost a second wake-up per sample in each process
// (the receive thread, then the service's thread), and a lockstep tick wakes
// five processes on two cores (docs/performance.md, the reactor).
//
// The service's own thread still reacts to deadlines, to its node's own
// conditions, and to samples that arrived while it was reacting itself: the
// receive thread only tries the lock (it holds the reader's lock, which the
// reacting thread may be about to take) and, when it cannot have it, leaves
// the sample to the service's thread through `missed()`.
#pragma once

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <functional>
#include <mutex>
#include <optional>

#include "ddsbot_node/node.hpp"
#include "ddsbot_dds/data_listener.hpp"

namespace ddsbot {

class Reactor {
 public:
  // One reaction and what follows it (status detail, RUNNING); run exclusively.
  using Step = std::function<Verdict()>;

  Reactor();
  // Make it before the participant, so that it outlives every reader it listens to.
  ~Reactor();
  Reactor(const Reactor&) = delete;
  Reactor& operator=(const Reactor&) = delete;

  // Samples on this reader call the step once armed; until then they trigger
  // missed(), as a writer matched or lost does.
  void listen(eprosima::fastdds::dds::DataReader& reader);
  // Triggered for the service's thread: a sample it must react to, or a verdict.
  eprosima::fastdds::dds::GuardCondition& missed() { return missed_; }

  // From now on, samples run `step` in the receive thread; unarmed, they
  // only trigger missed().
  void arm(Step step);
  // No more reactions in the receive thread; waits for one under way.
  void disarm();

  // Runs `fn` in the calling thread, never at the same time as a step.
  template <typename Fn>
  auto exclusive(Fn&& fn) {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    return fn();
  }
  // The service's thread, woken (and missed() cleared): the verdict a step in
  // the receive thread ended the run with, or else `step` here.
  Verdict react(const Step& step);

  // What a listened-to reader's new data calls, in the thread that received it.
  void on_sample();

 private:
  std::recursive_mutex mutex_;  // recursive: try_lock from a step's own writes
  int depth_ = 0;               // steps under way in this lock (re-entry guard)
  Step step_;
  std::optional<Verdict> ended_;
  eprosima::fastdds::dds::GuardCondition missed_;
  dds::DataListener listener_;
};

// Armed for its scope (with a step; a null step leaves it unarmed).
class ReactorArmed {
 public:
  ReactorArmed(Reactor& reactor, Reactor::Step step) : reactor_(reactor) {
    if (step) reactor_.arm(std::move(step));
  }
  ~ReactorArmed() { disarm(); }
  ReactorArmed(const ReactorArmed&) = delete;
  ReactorArmed& operator=(const ReactorArmed&) = delete;
  void disarm() { reactor_.disarm(); }

 private:
  Reactor& reactor_;
};

}  // namespace ddsbot
