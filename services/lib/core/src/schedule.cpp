#include "ddsbot_core/schedule.hpp"

#include <cmath>
#include <utility>

namespace ddsbot::core {

Schedule::Schedule(std::vector<Segment> segments) : segments_(std::move(segments)) {
  for (const Segment& segment : segments_) {
    start_s_.push_back(duration_s_);
    duration_s_ += segment.duration_s;
  }
}

namespace {

ScheduledReference wheels(double rad_s) {
  ScheduledReference ref;
  ref.is_body = false;
  ref.wheel_rad_s = rad_s;
  return ref;
}

ScheduledReference voltage(double voltage_v) {
  ScheduledReference ref;
  ref.is_body = false;
  ref.is_voltage = true;
  ref.voltage_v = voltage_v;
  return ref;
}

ScheduledReference body(double linear_m_s, double angular_rad_s) {
  ScheduledReference ref;
  ref.twist = BodyTwist{linear_m_s, angular_rad_s};
  return ref;
}

ScheduledReference evaluate(const Segment& s, double local_s) {
  switch (s.kind) {
    case SegmentKind::hold:
    case SegmentKind::step:
      return wheels(s.velocity_rad_s);
    case SegmentKind::ramp:
      return wheels(s.from_rad_s + (s.to_rad_s - s.from_rad_s) * local_s / s.duration_s);
    case SegmentKind::square: {
      const double phase_s = std::fmod(local_s, s.period_s);
      return wheels(phase_s < 0.5 * s.period_s ? s.high_rad_s : s.low_rad_s);
    }
    case SegmentKind::straight:
      return body(s.speed_m_s, 0.0);
    case SegmentKind::arc:
      return body(s.speed_m_s, s.angular_rad_s);
    case SegmentKind::spin:
      return body(0.0, s.angular_rad_s);
    case SegmentKind::stop:
      return body(0.0, 0.0);
    case SegmentKind::voltage:
      return voltage(s.voltage_v);
  }
  return body(0.0, 0.0);
}

}  // namespace

ScheduledReference Schedule::at(double t_s) const {
  // Linear search: scenarios have a handful of segments.
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const double end_s = start_s_[i] + segments_[i].duration_s;
    if (t_s >= start_s_[i] && t_s < end_s) {
      ScheduledReference ref = evaluate(segments_[i], t_s - start_s_[i]);
      ref.segment_index = static_cast<int>(i);
      return ref;
    }
  }
  return body(0.0, 0.0);
}

}  // namespace ddsbot::core
