#include "ddsbot_core/reference_tracker.hpp"

#include <cmath>
#include <iterator>

#include "ddsbot_core/stamp.hpp"

namespace ddsbot::core {

ReferenceTracker::ReferenceTracker(Side side, const DiffDriveKinematics& kinematics,
                                   ReferenceSource source, double timeout_s)
    : side_(side), kinematics_(kinematics), source_(source), timeout_ns_(to_ns(timeout_s)) {}

void ReferenceTracker::on_wheel_setpoint(std::int64_t stamp_ns, double velocity_rad_s) {
  if (source_ != ReferenceSource::body) insert(Entry{stamp_ns, velocity_rad_s, false, false, BodyTwist{}});
}

void ReferenceTracker::on_wheel_voltage(std::int64_t stamp_ns, double voltage_v) {
  if (source_ != ReferenceSource::body) insert(Entry{stamp_ns, voltage_v, true, false, BodyTwist{}});
}

void ReferenceTracker::on_body_command(std::int64_t stamp_ns, const BodyTwist& twist) {
  if (source_ != ReferenceSource::wheel) {
    insert(Entry{stamp_ns, kinematics_.wheel_speed_rad_s(side_, twist), false, true, twist});
  }
}

void ReferenceTracker::insert(const Entry& entry) {
  // Kept sorted by stamp; the same stamp again replaces the earlier value.
  auto it = history_.end();
  while (it != history_.begin() && std::prev(it)->stamp_ns > entry.stamp_ns) --it;
  if (it != history_.begin() && std::prev(it)->stamp_ns == entry.stamp_ns) {
    *std::prev(it) = entry;
    return;
  }
  history_.insert(it, entry);
  while (history_.size() > kHistory) history_.pop_front();
}

Reference ReferenceTracker::at(std::int64_t now_ns) const {
  Reference r;
  for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
    if (it->stamp_ns > now_ns) continue;
    if (!std::isfinite(it->value)) return r;
    if (now_ns - it->stamp_ns > timeout_ns_) {
      r.status = ReferenceStatus::stale;
      return r;
    }
    r.status = ReferenceStatus::ok;
    if (it->open_loop) {
      r.open_loop = true;
      r.voltage_v = it->value;
    } else {
      r.velocity_rad_s = it->value;
      r.from_body = it->from_body;
      r.body = it->body;
    }
    return r;
  }
  return r;
}

void ReferenceTracker::set_timeout(double timeout_s) { timeout_ns_ = to_ns(timeout_s); }

bool ReferenceTracker::has_stamp(std::int64_t stamp_ns) const {
  for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
    if (it->stamp_ns == stamp_ns) return true;
    if (it->stamp_ns < stamp_ns) return false;
  }
  return false;
}

}  // namespace ddsbot::core
