// The replayer: a recording's topics published again into a run, each
// sample as it was recorded (its seq and stamp), paced by its stamps at
// `rate` times real time. It is the graph's clock: the run ends when the
// recording does. So odometry, a controller or the recorder itself can run
// again on recorded wheel states, without the robot.
#pragma once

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
  double rate = 1.0;                // times real time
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

 private:
  struct Due {
    std::size_t publisher;
    std::uint64_t publish_time_ns;
    mcap::Bytes data;
  };
  Clock::time_point due_at(const Due& due) const;

  ReplayParams params_;
  std::vector<std::unique_ptr<Publisher>> publishers_;
  std::vector<Due> samples_;  // the replayed topics, in recorded order
  std::size_t next_ = 0;
  std::optional<Clock::time_point> started_;
  std::uint64_t first_ns_ = 0;
};

}  // namespace ddsbot::replay
