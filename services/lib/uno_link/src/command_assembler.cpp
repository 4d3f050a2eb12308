#include "ddsbot_uno_link/command_assembler.hpp"

#include <algorithm>

namespace ddsbot::gateway {

using core::Side;

void CommandAssembler::on_sample(std::uint64_t seq, std::int64_t stamp_ns, std::uint32_t fw_seq,
                                 std::int64_t now_ns) {
  newest_ = Sample{seq, stamp_ns, fw_seq};
  history_[seq % kHistory] = *newest_;
  if (!waiting_since_ns_) waiting_since_ns_ = now_ns;
}

void CommandAssembler::on_command(Side side, std::uint64_t state_seq, std::int64_t stamp_ns,
                                  double voltage_v) {
  std::optional<Answer>& answer = answer_[side];
  // Commands may cross on the way; an older one never replaces a newer.
  if (answer && state_seq <= answer->state_seq) return;
  answer = Answer{state_seq, stamp_ns, voltage_v, false};
}

std::optional<std::int64_t> CommandAssembler::deadline_ns() const {
  if (!waiting_since_ns_) return std::nullopt;
  return *waiting_since_ns_ + timeout_ns_;
}

std::optional<AssembledCommand> CommandAssembler::take(std::int64_t now_ns) {
  if (!newest_) return std::nullopt;  // nothing to answer yet
  const auto fresh = [&](Side side) { return answer_[side] && !answer_[side]->sent; };
  const bool both_fresh = fresh(Side::left) && fresh(Side::right);
  const bool timed_out = waiting_since_ns_ && now_ns >= *waiting_since_ns_ + timeout_ns_;
  if (!both_fresh && !timed_out) return std::nullopt;

  AssembledCommand out;
  out.waited_since_ns = waiting_since_ns_.value_or(now_ns);
  std::optional<std::uint64_t> oldest_answered;
  for (Side side : core::kSides) {
    std::optional<Answer>& answer = answer_[side];
    const bool usable = answer && answer->stamp_ns >= newest_->stamp_ns - timeout_ns_;
    out.zeroed[side] = !usable;
    out.voltage_v[side] = usable ? answer->voltage_v : 0.0;
    if (answer) answer->sent = true;
    if (usable)
      oldest_answered = std::min(oldest_answered.value_or(answer->state_seq), answer->state_seq);
  }
  const Sample& remembered = history_[oldest_answered.value_or(newest_->seq) % kHistory];
  out.answers_fw_seq =
      oldest_answered && remembered.seq == *oldest_answered ? remembered.fw_seq : newest_->fw_seq;
  waiting_since_ns_.reset();
  return out;
}

}  // namespace ddsbot::gateway
