// Plays the config's scenario. Its clock is the graph's, so the schedule
// follows simulated (or hardware) time, never the wall clock.
//
// In real time it follows the left wheel's state stream and publishes one
// tick ahead: on state k it sends the reference that takes effect at tick
// k+1 (stamped with that time). The reference for tick 0 goes out at start.
//
// In lockstep it would cost every tick a wake-up of its own and three
// datagrams (a state in, two setpoints out): a quarter of the graph's speed,
// measured (docs/performance.md). So there it follows the clock's tick
// digests instead, a batch of ticks at a time, and keeps the controllers
// supplied kAheadTicks ahead of the newest tick it has seen, in one sample
// (ReferencesAhead, Scenario.idl). Its per-tick setpoints and body commands
// then go only into the recorder's batches, so that a recording has them on
// their own topics as before. The schedule is a function of the stamp
// alone, so the references are the same either way.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "ddsbot_node/node.hpp"
#include "ddsbot_node/node_io.hpp"
#include "ddsbot_core/robot.hpp"
#include "ddsbot_core/schedule.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/MonitorPubSubTypes.h"
#include "msg/ScenarioPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"

namespace ddsbot::scenario {

// Lockstep: how far ahead of the newest digested tick the references go.
// A digest holds up to 64 ticks (TickDigestBatch), so the next one comes 64
// ticks after this one: three batches' lead leaves the scenario two of them
// to be late before a controller waits for it.
inline constexpr std::uint64_t kAheadTicks = 192;
// A batch holds at most the lead and the newest tick: within the bound of
// ReferencesAhead.references in Scenario.idl.
static_assert(kAheadTicks + 1 <= 256, "ReferencesAhead holds 256 references");

struct ScenarioParams {
  std::vector<core::Segment> segments;
  std::int64_t period_ns = 0;
  bool lockstep = false;  // follow the tick digests, references ahead
};

class ScenarioNode final : public Node {
 public:
  ScenarioNode(const ScenarioParams& params, NodeIo& io);

  Verdict start(Clock::time_point now) override;
  Verdict react(Clock::time_point now) override;

 private:
  void react_realtime();
  void react_lockstep();
  // Lockstep: every tick's reference not sent yet up to and including
  // `last_tick`, in one sample.
  void send_ahead_through(std::uint64_t last_tick);
  // Writes the reference in force at stamp_ns on its topics, and returns it.
  msg::TickReference publish_for(std::int64_t stamp_ns, bool announce = true);  // announce: log a new segment

  core::Schedule schedule_;
  std::int64_t period_ns_;
  bool lockstep_;
  Input<msg::WheelStatePubSubType> clock_reader_;        // real time
  Input<msg::TickDigestBatchPubSubType> digest_reader_;  // lockstep
  core::PerWheel<Output<msg::WheelSetpointPubSubType>> setpoint_writers_;
  Output<msg::BodyCommandPubSubType> body_writer_;
  Output<msg::ReferencesAheadPubSubType> ahead_writer_;  // lockstep
  std::optional<std::int64_t> last_clock_ns_;
  std::uint64_t seq_ = 0;
  int segment_ = -2;
  // Lockstep: the next tick whose reference is still to be sent, and the batch
  // being filled.
  std::uint64_t next_ahead_tick_ = 0;
  msg::ReferencesAhead ahead_;
  std::uint64_t ahead_seq_ = 0;
};

}  // namespace ddsbot::scenario
