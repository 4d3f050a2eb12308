// What a service's node implements: its reaction to its inputs. Everything
// else (signals, participant, status, heartbeat, the wait loop) belongs to
// ServiceMain, so that a new service is one small folder with a node in it.
#pragma once

#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ddsbot {

// What a reaction says about the service's life.
struct Verdict {
  enum class Kind { carry_on, finished, failed };
  Kind kind = Kind::carry_on;
  std::string why;  // for failed

  static Verdict carry_on() { return {}; }
  static Verdict finished() { return {Kind::finished, ""}; }
  static Verdict failed(std::string why) { return {Kind::failed, std::move(why)}; }
};

// Thrown while a node is built when its configuration cannot run here (a
// port path that is not the service's to replace, say): the service exits 2,
// as for a bad config, so that the launcher does not restart it.
struct ConfigRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Node {
 public:
  using Clock = std::chrono::steady_clock;
  virtual ~Node() = default;

  // Where a sample's reaction runs. On arrival: in Fast DDS's receive thread,
  // a wake-up less per sample, for the nodes that answer (see Reactor).
  // Batched: in the service's own thread, which takes what has come since it
  // last woke; for a sink of many topics, whose reaction to every single
  // sample would hold up the receive thread (the recorder).
  enum class Wake { on_arrival, batched };
  virtual Wake wake() const { return Wake::on_arrival; }
  // A batched node's samples wake it at most once per this interval: what
  // comes in between waits for its next turn, taken together. Its deadline,
  // its own conditions (NodeIo::wake_on) and signals still wake it on time.
  // Zero: every arrival wakes it. Each wake-up of a process beside a
  // lockstep graph's delays a tick somewhere on the machine's few cores.
  virtual Clock::duration react_interval() const { return Clock::duration::zero(); }

  // READY waits for this; asked again on every wake-up until true. A gateway
  // is ready once its hardware has answered, say.
  virtual bool ready() { return true; }
  // Once READY and, for the graph's clock, once every other service is: the
  // first outputs.
  virtual Verdict start(Clock::time_point now) {
    (void)now;
    return Verdict::carry_on();
  }
  // Inputs arrived, or the deadline passed: drain the readers, react.
  virtual Verdict react(Clock::time_point now) = 0;
  // When to be woken even without input; nullopt: only by input.
  virtual std::optional<Clock::time_point> deadline() const { return std::nullopt; }
  // The run ended normally: deliver what the others still need.
  virtual void finish() {}
  // The service is ending, however (finished, failed or stopped): leave the
  // world safe, e.g. command the motors to 0.
  virtual void shutdown() {}
  // What the node is doing, for its status (a gateway: the link's state).
  virtual std::string status_detail() const { return {}; }
  // Lines for the log at exit: statistics, latencies.
  virtual std::vector<std::string> report() const { return {}; }
};

}  // namespace ddsbot
