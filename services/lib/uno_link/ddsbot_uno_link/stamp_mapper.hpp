// The firmware's sample numbers and times (since its sample 0), as the run's
// sequence numbers and stamps: the same numbers, unwrapped from 32 to 64
// bits, so that a restarted gateway maps them exactly as its predecessor
// did. After a board reset the firmware counts from 0 again: the run goes on
// where the last session stopped (one period later), so every consumer sees
// both grow.
#pragma once

#include <cstdint>
#include <optional>

namespace ddsbot::gateway {

struct RunSample {
  std::uint64_t seq = 0;
  std::int64_t stamp_ns = 0;
};

class StampMapper {
 public:
  explicit StampMapper(std::int64_t period_ns) : period_ns_(period_ns) {}

  // The next telemetry frame of the current session (or the first of a new
  // one after board_reset()).
  RunSample map(std::uint32_t fw_seq, std::uint32_t fw_time_us);
  // A firmware time of the current session (an edge, shortly before the
  // sample just mapped), as a run stamp.
  std::int64_t stamp_of(std::uint32_t fw_time_us) const;
  // The board restarted: its seq and clock start again from 0.
  void board_reset() { reset_ = true; }
  // Firmware samples skipped within the session (seq gaps), in total.
  std::uint64_t lost() const { return lost_; }

 private:
  std::int64_t period_ns_;
  bool reset_ = true;
  std::optional<RunSample> last_;
  // Current session: the firmware's seq and time unwrapped, and what the
  // run adds to them (0 until a board reset).
  std::uint64_t fw_seq64_ = 0;
  std::uint32_t fw_seq32_ = 0;
  std::int64_t fw_time64_us_ = 0;
  std::uint32_t fw_time32_us_ = 0;
  RunSample offset_;
  std::uint64_t lost_ = 0;
};

}  // namespace ddsbot::gateway
