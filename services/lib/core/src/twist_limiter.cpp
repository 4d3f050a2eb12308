#include "ddsbot_core/twist_limiter.hpp"

#include <algorithm>
#include <cmath>

namespace ddsbot::core {

namespace {

double bounded(double value, double bound) {
  return bound > 0 ? std::clamp(value, -bound, bound) : value;
}

}  // namespace

double AxisLimiter::step(double target, double dt_s) {
  if (limits_.max_speed > 0) target = std::min(target, limits_.max_speed);
  if (limits_.max_reverse_speed > 0) target = std::max(target, -limits_.max_reverse_speed);
  if (!(dt_s > 0)) return speed_;
  const double error = target - speed_;
  // Speeding up: the change points away from zero speed.
  const bool speeding_up = (speed_ >= 0 && error > 0) || (speed_ <= 0 && error < 0);
  double a = error / dt_s;
  if (limits_.max_jerk > 0) {
    const double j = limits_.max_jerk;
    // Low enough that, falling by j*dt a tick, it reaches zero at the
    // target: the distance it still covers, a^2/(2j) + a*dt/2 in ticks of
    // dt, at most |error|.
    const double cap = j * (std::sqrt(dt_s * dt_s / 4 + 2 * std::fabs(error) / j) - dt_s / 2);
    a = bounded(a, cap);
    a = std::clamp(a, acceleration_ - j * dt_s, acceleration_ + j * dt_s);
  }
  a = bounded(a, speeding_up ? limits_.max_acceleration : limits_.max_deceleration);
  // Unbounded, the step lands on the target exactly (not a rounding off it);
  // never past it in one step (the jerk's floor on |a| could).
  double next = a == error / dt_s ? target : speed_ + a * dt_s;
  if ((error >= 0 && next > target) || (error <= 0 && next < target)) next = target;
  acceleration_ = (next - speed_) / dt_s;
  speed_ = next;
  return speed_;
}

}  // namespace ddsbot::core
