#include "ddsbot_core/reference_tracker.hpp"

#include <cmath>
#include <iterator>

#include "ddsbot_core/stamp.hpp"

namespace ddsbot::core {

ReferenceTracker::ReferenceTracker(Side side, const DiffDriveKinematics& kinematics,
                                   ReferenceSource source, double timeout_s)
    : side_(side), kinematics_(kinematics), source_(source), timeout_ns_(to_ns(timeout_s)) {}

void ReferenceTracker::on_wheel_setpoint(std::int64_t stamp_ns, double velocity_rad_s) {
  if (source_ != ReferenceSource::body) insert(stamp_ns, velocity_rad_s);
}

void ReferenceTracker::on_body_command(std::int64_t stamp_ns, const BodyTwist& twist) {
  if (source_ != ReferenceSource::wheel) {
    insert(stamp_ns, kinematics_.wheel_speed_rad_s(side_, twist));
  }
}

void ReferenceTracker::insert(std::int64_t stamp_ns, double velocity_rad_s) {
  // Kept sorted by stamp; the same stamp again replaces the earlier value.
  auto it = history_.end();
  while (it != history_.begin() && std::prev(it)->stamp_ns > stamp_ns) --it;
  if (it != history_.begin() && std::prev(it)->stamp_ns == stamp_ns) {
    std::prev(it)->velocity_rad_s = velocity_rad_s;
    return;
  }
  history_.insert(it, Entry{stamp_ns, velocity_rad_s});
  while (history_.size() > kHistory) history_.pop_front();
}

Reference ReferenceTracker::at(std::int64_t now_ns) const {
  for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
    if (it->stamp_ns > now_ns) continue;
    if (!std::isfinite(it->velocity_rad_s)) return Reference{ReferenceStatus::none, 0.0};
    if (now_ns - it->stamp_ns > timeout_ns_) return Reference{ReferenceStatus::stale, 0.0};
    return Reference{ReferenceStatus::ok, it->velocity_rad_s};
  }
  return Reference{ReferenceStatus::none, 0.0};
}

std::optional<std::int64_t> ReferenceTracker::latest_stamp_ns() const {
  if (history_.empty()) return std::nullopt;
  return history_.back().stamp_ns;
}

}  // namespace ddsbot::core
