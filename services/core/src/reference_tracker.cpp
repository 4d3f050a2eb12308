#include "ddsbot_core/reference_tracker.hpp"

#include <cmath>

namespace ddsbot::core {

ReferenceTracker::ReferenceTracker(Side side, const DiffDriveKinematics& kinematics,
                                   ReferenceSource source, double timeout_s)
    : side_(side),
      kinematics_(kinematics),
      source_(source),
      timeout_ns_(static_cast<std::int64_t>(std::llround(timeout_s * 1e9))) {}

void ReferenceTracker::on_wheel_setpoint(std::int64_t stamp_ns, double velocity_rad_s) {
  if (source_ == ReferenceSource::body) return;
  // Samples arrive in order per writer; between writers, the newer stamp wins.
  if (has_value_ && stamp_ns < stamp_ns_) return;
  has_value_ = true;
  stamp_ns_ = stamp_ns;
  velocity_rad_s_ = velocity_rad_s;
}

void ReferenceTracker::on_body_command(std::int64_t stamp_ns, const BodyTwist& twist) {
  if (source_ == ReferenceSource::wheel) return;
  if (has_value_ && stamp_ns < stamp_ns_) return;
  has_value_ = true;
  stamp_ns_ = stamp_ns;
  velocity_rad_s_ = kinematics_.wheel_speed_rad_s(side_, twist);
}

Reference ReferenceTracker::at(std::int64_t now_ns) const {
  if (!has_value_ || !std::isfinite(velocity_rad_s_)) return Reference{ReferenceStatus::none, 0.0};
  if (now_ns - stamp_ns_ > timeout_ns_) return Reference{ReferenceStatus::stale, 0.0};
  return Reference{ReferenceStatus::ok, velocity_rad_s_};
}

std::optional<std::int64_t> ReferenceTracker::latest_stamp_ns() const {
  if (!has_value_) return std::nullopt;
  return stamp_ns_;
}

}  // namespace ddsbot::core
