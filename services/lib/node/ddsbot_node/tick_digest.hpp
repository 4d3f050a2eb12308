// The clock's side of ddsbot/monitor/ticks: it adds each tick it published,
// and the batches go out when full, after tick 1 and at finish(). So the
// launcher's summary sees every tick, and the graph's critical path carries
// one extra sample per batch instead of three per tick.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>

#include "ddsbot_node/node_io.hpp"
#include "ddsbot_core/pose.hpp"
#include "ddsbot_core/side.hpp"
#include "msg/MonitorPubSubTypes.h"

namespace ddsbot {

class TickDigestWriter {
 public:
  explicit TickDigestWriter(NodeIo& io);

  // What the digest keeps of one wheel's state.
  struct Wheel {
    double velocity_rad_s = 0.0;
    std::int64_t counts = 0;
  };
  // One tick: both wheels' state at `stamp_ns`, and the truth where there is one.
  void add(std::uint64_t seq, std::int64_t stamp_ns, const core::PerWheel<Wheel>& wheels,
           const std::optional<core::Pose2D>& truth = std::nullopt);
  // Sends what is pending, then waits (bounded) until the launcher has it.
  bool finish(std::chrono::milliseconds timeout);

 private:
  void flush();

  Output<msg::TickDigestBatchPubSubType> writer_;
  msg::TickDigestBatch batch_;
  std::uint64_t batch_seq_ = 0;
};

}  // namespace ddsbot
