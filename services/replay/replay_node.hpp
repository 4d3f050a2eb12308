// The replayer: a recording's topics published again into a run, each
// sample as it was recorded (its seq and stamp), paced by its stamps at
// `rate` times real time, or in lockstep: one recorded tick (the samples of
// one stamp) at a time, the next once the replayed services have answered
// it on their outputs. It is the graph's clock: the run ends when the
// recording does. So odometry, a controller or the recorder itself can run
// again on recorded wheel states, without the robot.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ddsbot_mcap/records.hpp"
#include "ddsbot_node/node.hpp"
#include "ddsbot_node/node_io.hpp"

namespace ddsbot::replay {

struct ReplayParams {
  std::string file;                 // recording.mcap
  std::vector<std::string> topics;  // what to publish; empty: default_topics()
  double rate = 1.0;                // times real time (not in lockstep)
  // Lockstep: after each tick that holds a wheel state, wait until every
  // topic here has a sample stamped at or after it (the replayed services'
  // outputs), and fail when one has none for `answer_timeout_s`.
  bool lockstep = false;
  std::vector<std::string> answers;
  double answer_timeout_s = 5.0;
};

// The wheel states and commands, and the clock's tick digests: what
// odometry and the launcher's summary need.
std::vector<std::string> default_topics();

class ReplayNode final : public Node {
 public:
  ReplayNode(ReplayParams params, NodeIo& io);
  ~ReplayNode() override;

  Verdict start(Clock::time_point now) override;
  Verdict react(Clock::time_point now) override;
  std::optional<Clock::time_point> deadline() const override;
  void finish() override;
  std::vector<std::string> report() const override;

  struct Publisher;  // one replayed topic (replay_node.cpp)
  struct Answer;     // lockstep: one awaited output (replay_node.cpp)

 private:
  struct Due {
    std::size_t publisher;
    std::uint64_t publish_time_ns;
    mcap::Bytes data;
    bool is_tick = false;  // a wheel state: its services answer it
  };
  Clock::time_point due_at(const Due& due) const;
  Verdict react_lockstep(Clock::time_point now);
  bool answered() const;  // every answer reached the last published tick
  void publish_range(std::size_t begin, std::size_t end, bool again);

  ReplayParams params_;
  std::vector<std::unique_ptr<Publisher>> publishers_;
  std::vector<std::unique_ptr<Answer>> answers_;
  std::optional<std::int64_t> awaited_ns_;  // lockstep: the tick being answered
  std::int64_t waited_since_ns_ = 0;
  std::int64_t resend_at_ns_ = 0;           // lockstep: when the awaited tick goes out again
  std::size_t tick_begin_ = 0, tick_end_ = 0;  // lockstep: its samples
  std::size_t ticks_ = 0;
  std::size_t resends_ = 0;
  std::vector<Due> samples_;  // the replayed topics, in recorded order
  std::size_t next_ = 0;
  std::optional<Clock::time_point> started_;
  std::uint64_t first_ns_ = 0;
};

}  // namespace ddsbot::replay
