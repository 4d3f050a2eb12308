// The body-twist limiter, as diff_drive_controller's speed limiter does it:
// each axis (linear, angular) held within a speed, an acceleration (speeding
// up), a deceleration (slowing down) and a jerk bound, stepped once per
// tick by dt. A jerk bound gives S-curves: the acceleration rises and falls
// at most at the jerk, and is kept low enough (|a| <= about sqrt(2*J*|error|))
// that it is back to zero as the speed reaches its target, without
// overshoot. A bound of 0 is no bound.
#pragma once

#include "ddsbot_core/kinematics.hpp"

namespace ddsbot::core {

struct AxisLimits {
  double max_speed = 0;          // forward (or counter-clockwise), m/s or rad/s
  double max_reverse_speed = 0;  // backward (or clockwise), as a magnitude
  double max_acceleration = 0;   // |speed| growing, per s
  double max_deceleration = 0;   // |speed| shrinking, per s
  double max_jerk = 0;           // change of acceleration, per s^2
  bool any() const {
    return max_speed > 0 || max_reverse_speed > 0 || max_acceleration > 0 ||
           max_deceleration > 0 || max_jerk > 0;
  }
};

struct TwistLimits {
  AxisLimits linear;   // m/s, m/s^2, m/s^3
  AxisLimits angular;  // rad/s, rad/s^2, rad/s^3
  bool any() const { return linear.any() || angular.any(); }
};

class AxisLimiter {
 public:
  explicit AxisLimiter(const AxisLimits& limits) : limits_(limits) {}
  // The speed to command this tick, `dt_s` after the last, towards `target`.
  double step(double target, double dt_s);
  void reset() { speed_ = 0, acceleration_ = 0; }
  void set_limits(const AxisLimits& limits) { limits_ = limits; }
  double speed() const { return speed_; }
  double acceleration() const { return acceleration_; }

 private:
  AxisLimits limits_;
  double speed_ = 0;
  double acceleration_ = 0;
};

class TwistLimiter {
 public:
  explicit TwistLimiter(const TwistLimits& limits)
      : active_(limits.any()), linear_(limits.linear), angular_(limits.angular) {}
  bool active() const { return active_; }
  BodyTwist step(const BodyTwist& target, double dt_s) {
    if (!active_) return target;
    return BodyTwist{linear_.step(target.linear_m_s, dt_s), angular_.step(target.angular_rad_s, dt_s)};
  }
  // New bounds from the next step on, from where it is.
  void set_limits(const TwistLimits& limits) {
    active_ = limits.any();
    linear_.set_limits(limits.linear);
    angular_.set_limits(limits.angular);
  }
  // Not following a body command (a wheel setpoint, or none): from rest again.
  void reset() {
    linear_.reset();
    angular_.reset();
  }

 private:
  bool active_;
  AxisLimiter linear_, angular_;
};

}  // namespace ddsbot::core
