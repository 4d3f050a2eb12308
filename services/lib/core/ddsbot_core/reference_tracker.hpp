// Which wheel speed a controller should follow at a given instant: the newest
// of its wheel setpoints and body commands (through diff-drive kinematics)
// stamped at or before that instant, judged by message stamps, never by wall
// time. References may arrive ahead of time: in real time the scenario
// publishes the one for the next tick as soon as it sees the current one, and
// in lockstep those of a few batches of ticks ahead (Scenario.idl), which
// takes it off the critical path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>

#include "ddsbot_core/kinematics.hpp"
#include "ddsbot_core/side.hpp"

namespace ddsbot::core {

enum class ReferenceSource { any, wheel, body };

enum class ReferenceStatus { ok, none, stale };

struct Reference {
  ReferenceStatus status = ReferenceStatus::none;
  double velocity_rad_s = 0.0;  // 0 unless status is ok
  bool open_loop = false;       // an experiment's voltage, for the motor as it is
  double voltage_v = 0.0;       // 0 unless status is ok and open_loop
  bool from_body = false;       // a body command's, through the kinematics
  BodyTwist body;               // that body command, when from_body
};

class ReferenceTracker {
 public:
  ReferenceTracker(Side side, const DiffDriveKinematics& kinematics, ReferenceSource source,
                   double timeout_s);

  void on_wheel_setpoint(std::int64_t stamp_ns, double velocity_rad_s);
  // An open-loop experiment's voltage; it times out like a speed.
  void on_wheel_voltage(std::int64_t stamp_ns, double voltage_v);
  void on_body_command(std::int64_t stamp_ns, const BodyTwist& twist);

  // The reference in force at now_ns: stale when older than the timeout.
  Reference at(std::int64_t now_ns) const;
  // A reference stamped exactly then was received (and is still kept).
  bool has_stamp(std::int64_t stamp_ns) const;
  void set_timeout(double timeout_s);

 private:
  struct Entry {
    std::int64_t stamp_ns;
    double value;  // rad/s, or V when open_loop
    bool open_loop;
    bool from_body = false;
    BodyTwist body{};
  };
  void insert(const Entry& entry);
  // The first kept reference stamped after stamp_ns.
  std::deque<Entry>::const_iterator after(std::int64_t stamp_ns) const;

  // References, oldest first: enough for the lockstep scenario's lead
  // (scenario::kAheadTicks, 192 ticks, plus the 64 of the digest it answers)
  // and a few ticks behind, for samples that arrive out of order between the
  // topics.
  static constexpr std::size_t kHistory = 512;

  Side side_;
  DiffDriveKinematics kinematics_;
  ReferenceSource source_;
  std::int64_t timeout_ns_;
  std::deque<Entry> history_;
};

}  // namespace ddsbot::core
