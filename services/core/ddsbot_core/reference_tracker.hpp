// Which wheel speed a controller should follow right now: the newest of its
// wheel setpoint and the body command (through diff-drive kinematics), judged
// by message stamps, never by wall time.
#pragma once

#include <cstdint>
#include <optional>

#include "ddsbot_core/kinematics.hpp"
#include "ddsbot_core/side.hpp"

namespace ddsbot::core {

enum class ReferenceSource { any, wheel, body };

enum class ReferenceStatus { ok, none, stale };

struct Reference {
  ReferenceStatus status = ReferenceStatus::none;
  double velocity_rad_s = 0.0;  // 0 unless status is ok
};

class ReferenceTracker {
 public:
  ReferenceTracker(Side side, const DiffDriveKinematics& kinematics, ReferenceSource source,
                   double timeout_s);

  void on_wheel_setpoint(std::int64_t stamp_ns, double velocity_rad_s);
  void on_body_command(std::int64_t stamp_ns, const BodyTwist& twist);

  // The reference for a state stamped now_ns: stale when older than the timeout.
  Reference at(std::int64_t now_ns) const;
  // Stamp of the newest accepted reference, if any.
  std::optional<std::int64_t> latest_stamp_ns() const;

 private:
  Side side_;
  DiffDriveKinematics kinematics_;
  ReferenceSource source_;
  std::int64_t timeout_ns_;
  bool has_value_ = false;
  std::int64_t stamp_ns_ = 0;
  double velocity_rad_s_ = 0.0;
};

}  // namespace ddsbot::core
