// A scenario as a function of simulated time: segments played one after the
// other. Wheel segments give both wheels' setpoints; path segments give a body
// twist. After the last segment the robot is told to stop.
#pragma once

#include <vector>

#include "ddsbot_core/kinematics.hpp"

namespace ddsbot::core {

// voltage: both wheels' motor voltage straight, with no velocity loop (an
// open-loop experiment, course §3.3).
enum class SegmentKind { hold, step, ramp, square, straight, arc, spin, stop, voltage };

// One scenario segment; its defaults are in the config's declaration table.
struct Segment {
  SegmentKind kind{};
  double duration_s{};
  double velocity_rad_s{};  // hold, step
  double from_rad_s{};      // ramp
  double to_rad_s{};
  double low_rad_s{};  // square: high for the first half of each period
  double high_rad_s{};
  double period_s{};
  double speed_m_s{};      // straight, arc
  double angular_rad_s{};  // arc, spin, counter-clockwise positive
  double voltage_v{};      // voltage
};

struct ScheduledReference {
  bool is_body = true;  // body twist, or the same speed for both wheels
  double wheel_rad_s = 0.0;
  bool is_voltage = false;  // the wheels get voltage_v, open loop (is_body is false)
  double voltage_v = 0.0;
  BodyTwist twist;
  int segment_index = -1;  // -1 after the end
};

class Schedule {
 public:
  explicit Schedule(std::vector<Segment> segments);

  ScheduledReference at(double t_s) const;
  double duration_s() const { return duration_s_; }
  std::size_t segments() const { return segments_.size(); }

 private:
  std::vector<Segment> segments_;
  std::vector<double> start_s_;
  double duration_s_ = 0.0;
};

}  // namespace ddsbot::core
