#include "ddsbot_node/tick_digest.hpp"

#include "ddsbot_node/topics.hpp"

namespace ddsbot {

namespace {
constexpr std::size_t kTicksPerBatch = 64;  // the bound of TickDigestBatch.ticks in Monitor.idl
}  // namespace

TickDigestWriter::TickDigestWriter(NodeIo& io)
    : writer_(
          io.writer<msg::TickDigestBatchPubSubType>(topics::kTickDigest, dds::Writers::exclusive)) {
  batch_.ticks().reserve(kTicksPerBatch);
}

void TickDigestWriter::add(std::uint64_t seq, std::int64_t stamp_ns,
                           const core::PerWheel<Wheel>& wheels,
                           const std::optional<core::Pose2D>& truth) {
  msg::TickDigest tick;
  tick.seq(seq);
  tick.stamp_ns(stamp_ns);
  tick.written_ns(std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count());
  tick.left_velocity_rad_s(wheels[core::Side::left].velocity_rad_s);
  tick.right_velocity_rad_s(wheels[core::Side::right].velocity_rad_s);
  tick.left_counts(wheels[core::Side::left].counts);
  tick.right_counts(wheels[core::Side::right].counts);
  tick.has_truth(truth.has_value());
  if (truth) {
    tick.x_m(truth->x_m);
    tick.y_m(truth->y_m);
    tick.phi_rad(truth->phi_rad);
  }
  batch_.ticks().push_back(tick);
  // Tick 1 exists once every wheel answered: the launcher reports the match.
  if (batch_.ticks().size() >= kTicksPerBatch || seq == 1) flush();
}

void TickDigestWriter::flush() {
  if (batch_.ticks().empty()) return;
  batch_.header().seq(batch_seq_++);
  batch_.header().stamp_ns(batch_.ticks().back().stamp_ns());
  writer_.write(batch_);
  batch_.ticks().clear();
}

bool TickDigestWriter::finish(std::chrono::milliseconds timeout) {
  flush();
  return writer_.wait_for_acknowledgments(timeout);
}

}  // namespace ddsbot
