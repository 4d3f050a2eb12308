// The raw Fast DDS round trip between two processes, with the project's own
// participant, QoS, transport and types: the bound a lockstep tick is
// measured against (`ddsbot bench`). The ping side writes a WheelState,
// the echo side writes it straight back, and the ping side sends the next
// only when the answer is in: one sample in flight, as in lockstep.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ddsbot_node/node.hpp"
#include "ddsbot_node/node_io.hpp"
#include "ddsbot_core/latency_histogram.hpp"
#include "msg/WheelPubSubTypes.h"

namespace ddsbot::bench {

enum class Role { ping, echo };

struct PingPongParams {
  Role role = Role::ping;
  std::uint64_t samples = 2000;  // measured
  std::uint64_t warmup = 200;    // sent first, not measured
  bool reliable = false;         // reliable QoS, not the control path's best effort
};

class PingPongNode final : public Node {
 public:
  PingPongNode(const PingPongParams& params, NodeIo& io);

  Verdict start(Clock::time_point now) override;
  Verdict react(Clock::time_point now) override;
  std::vector<std::string> report() const override;

 private:
  void send(std::uint64_t seq, Clock::time_point now);

  PingPongParams params_;
  Input<msg::WheelStatePubSubType> reader_;
  Output<msg::WheelStatePubSubType> writer_;
  std::optional<Clock::time_point> sent_at_;
  std::uint64_t next_seq_ = 0;
  core::LatencyHistogram round_trip_;
};

}  // namespace ddsbot::bench
