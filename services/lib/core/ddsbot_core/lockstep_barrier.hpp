// Command bookkeeping for the plant's two clocks.
#pragma once

#include <cstdint>
#include <vector>

#include "ddsbot_core/side.hpp"

namespace ddsbot::core {

// Lockstep: tick k may be stepped only once every wheel's command answering
// state k has arrived. Commands for other ticks are ignored.
class LockstepBarrier {
 public:
  void expect(std::uint64_t tick);
  // True if the command answers the expected tick (and was taken).
  bool offer(Side side, std::uint64_t state_seq, double voltage_v);
  bool complete() const;
  std::vector<Side> missing() const;
  std::uint64_t expected_tick() const { return tick_; }
  const PerWheel<double>& voltages() const { return voltages_; }

 private:
  std::uint64_t tick_ = 0;
  PerWheel<bool> received_;
  PerWheel<double> voltages_;
};

// Realtime: the newest command per wheel, applied only while it is fresh by
// message time; a stale or missing command applies 0 V, never the last value.
class CommandHold {
 public:
  void offer(Side side, std::int64_t stamp_ns, double voltage_v);
  double voltage_at(Side side, std::int64_t now_ns, std::int64_t timeout_ns) const;
  bool fresh(Side side, std::int64_t now_ns, std::int64_t timeout_ns) const;

 private:
  PerWheel<bool> has_;
  PerWheel<std::int64_t> stamp_ns_;
  PerWheel<double> voltage_v_;
};

}  // namespace ddsbot::core
