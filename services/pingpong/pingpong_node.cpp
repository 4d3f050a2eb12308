#include "pingpong_node.hpp"

#include <cstdio>

#include "ddsbot_node/topics.hpp"

namespace ddsbot::bench {

PingPongNode::PingPongNode(const PingPongParams& params, NodeIo& io)
    : params_(params),
      reader_(io.reader<msg::WheelStatePubSubType>(
          topics::bench_topic(params.role == Role::ping ? "pong" : "ping", params.reliable),
          params.reliable ? dds::Channel::stream : dds::Channel::latest)),
      writer_(io.writer<msg::WheelStatePubSubType>(
          topics::bench_topic(params.role == Role::ping ? "ping" : "pong", params.reliable))) {}

void PingPongNode::send(std::uint64_t seq, Clock::time_point now) {
  msg::WheelState sample;
  sample.header().seq(seq);
  sample.header().stamp_ns(static_cast<std::int64_t>(seq) * 10'000'000);
  sent_at_ = now;
  writer_.write(sample);
}

Verdict PingPongNode::start(Clock::time_point now) {
  if (params_.role == Role::ping) send(next_seq_++, now);
  return Verdict::carry_on();
}

Verdict PingPongNode::react(Clock::time_point) {
  msg::WheelState sample;
  while (reader_.take(sample)) {
    if (params_.role == Role::echo) {
      writer_.write(sample);
      continue;
    }
    // Only the answer to the sample in flight counts (a transient-local
    // history replayed at matching does not).
    if (!sent_at_ || sample.header().seq() + 1 != next_seq_) continue;
    const Clock::time_point now = Clock::now();
    if (sample.header().seq() >= params_.warmup) {
      round_trip_.record(
          std::chrono::duration_cast<std::chrono::nanoseconds>(now - *sent_at_).count());
    }
    if (round_trip_.count() >= params_.samples) return Verdict::finished();
    send(next_seq_++, now);
  }
  return Verdict::carry_on();
}

std::vector<std::string> PingPongNode::report() const {
  if (params_.role != Role::ping || round_trip_.count() == 0) return {};
  char line[200];
  std::snprintf(line, sizeof line,
                "ping-pong round trip: n=%llu median %.0f us, p99 %.0f us, max %.0f us",
                static_cast<unsigned long long>(round_trip_.count()),
                1e-3 * static_cast<double>(round_trip_.quantile_ns(0.5)),
                1e-3 * static_cast<double>(round_trip_.quantile_ns(0.99)),
                1e-3 * static_cast<double>(round_trip_.max_ns()));
  return {line};
}

}  // namespace ddsbot::bench
