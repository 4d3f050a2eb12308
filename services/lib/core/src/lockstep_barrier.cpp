#include "ddsbot_core/lockstep_barrier.hpp"

#include <cmath>

namespace ddsbot::core {

void LockstepBarrier::expect(std::uint64_t tick) {
  tick_ = tick;
  received_ = {};
  voltages_ = {};
}

bool LockstepBarrier::offer(Side side, std::uint64_t state_seq, double voltage_v) {
  if (state_seq != tick_) return false;
  received_[side] = true;
  voltages_[side] = std::isfinite(voltage_v) ? voltage_v : 0.0;
  return true;
}

bool LockstepBarrier::complete() const { return received_[Side::left] && received_[Side::right]; }

std::vector<Side> LockstepBarrier::missing() const {
  std::vector<Side> sides;
  for (Side side : kSides) {
    if (!received_[side]) sides.push_back(side);
  }
  return sides;
}

void CommandHold::offer(Side side, std::int64_t stamp_ns, double voltage_v) {
  if (has_[side] && stamp_ns < stamp_ns_[side]) return;
  has_[side] = true;
  stamp_ns_[side] = stamp_ns;
  voltage_v_[side] = std::isfinite(voltage_v) ? voltage_v : 0.0;
}

bool CommandHold::fresh(Side side, std::int64_t now_ns, std::int64_t timeout_ns) const {
  return has_[side] && now_ns - stamp_ns_[side] <= timeout_ns;
}

double CommandHold::voltage_at(Side side, std::int64_t now_ns, std::int64_t timeout_ns) const {
  return fresh(side, now_ns, timeout_ns) ? voltage_v_[side] : 0.0;
}

}  // namespace ddsbot::core
