#include "ddsbot_core/reference_tracker.hpp"

#include <algorithm>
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

std::deque<ReferenceTracker::Entry>::const_iterator ReferenceTracker::after(
    std::int64_t stamp_ns) const {
  return std::upper_bound(history_.begin(), history_.end(), stamp_ns,
                          [](std::int64_t s, const Entry& e) { return s < e.stamp_ns; });
}

void ReferenceTracker::insert(const Entry& entry) {
  // Kept sorted by stamp; the same stamp again replaces the earlier value.
  // Most come in stamp order: then it goes at the end without a search.
  auto it = history_.end();
  if (!history_.empty() && history_.back().stamp_ns > entry.stamp_ns) {
    it = history_.begin() + (after(entry.stamp_ns) - history_.cbegin());
  }
  if (it != history_.begin() && std::prev(it)->stamp_ns == entry.stamp_ns) {
    *std::prev(it) = entry;
    return;
  }
  history_.insert(it, entry);
  while (history_.size() > kHistory) history_.pop_front();
}

Reference ReferenceTracker::at(std::int64_t now_ns) const {
  Reference r;
  // The newest stamped at or before now_ns decides.
  const auto next = after(now_ns);
  if (next == history_.begin()) return r;
  const Entry& e = *std::prev(next);
  if (!std::isfinite(e.value)) return r;
  if (now_ns - e.stamp_ns > timeout_ns_) {
    r.status = ReferenceStatus::stale;
    return r;
  }
  r.status = ReferenceStatus::ok;
  if (e.open_loop) {
    r.open_loop = true;
    r.voltage_v = e.value;
  } else {
    r.velocity_rad_s = e.value;
    r.from_body = e.from_body;
    r.body = e.body;
  }
  return r;
}

void ReferenceTracker::set_timeout(double timeout_s) { timeout_ns_ = to_ns(timeout_s); }

bool ReferenceTracker::has_stamp(std::int64_t stamp_ns) const {
  const auto next = after(stamp_ns);
  return next != history_.begin() && std::prev(next)->stamp_ns == stamp_ns;
}

}  // namespace ddsbot::core
