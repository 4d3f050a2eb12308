// Plays the config's scenario. Its clock is the left wheel's state stream, so
// the schedule follows simulated (or hardware) time, never the wall clock. It
// publishes one tick ahead: on state k it sends the reference that takes effect
// at tick k+1 (stamped with that time), so in lockstep the controllers already
// hold it when state k+1 arrives, and the critical path is plant -> controller
// -> plant. The reference for tick 0 goes out at start.
#pragma once

#include <optional>
#include <vector>

#include "ddsbot_node/node.hpp"
#include "ddsbot_node/node_io.hpp"
#include "ddsbot_core/robot.hpp"
#include "ddsbot_core/schedule.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"

namespace ddsbot::scenario {

class ScenarioNode final : public Node {
 public:
  ScenarioNode(std::vector<core::Segment> segments, std::int64_t period_ns, NodeIo& io);

  Verdict start(Clock::time_point now) override;
  Verdict react(Clock::time_point now) override;

 private:
  void publish_for(std::int64_t stamp_ns, bool announce = true);  // announce: log a new segment

  core::Schedule schedule_;
  std::int64_t period_ns_;
  Input<msg::WheelStatePubSubType> clock_reader_;
  core::PerWheel<Output<msg::WheelSetpointPubSubType>> setpoint_writers_;
  Output<msg::BodyCommandPubSubType> body_writer_;
  std::optional<std::int64_t> last_clock_ns_;
  std::uint64_t seq_ = 0;
  int segment_ = -2;
};

}  // namespace ddsbot::scenario
