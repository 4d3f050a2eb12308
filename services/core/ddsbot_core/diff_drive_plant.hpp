// The simulated robot: two first-order wheels behind an 8-bit PWM, integer
// encoders, and the true pose integrated from the true wheel motion.
#pragma once

#include <cstdint>
#include <random>

#include "ddsbot_core/motor_model.hpp"
#include "ddsbot_core/pose.hpp"
#include "ddsbot_core/pwm.hpp"
#include "ddsbot_core/side.hpp"

namespace ddsbot::core {

struct PlantParams {
  PerWheel<MotorParams> motors;
  PwmParams pwm;
  double wheel_radius_m = 0.035;
  double wheel_base_m = 0.20;
  int counts_per_rev = 3200;
  double sample_period_s = 0.01;
  int ground_truth_substeps = 20;
  // Velocity noise, std dev in rad/s, as the seed's band-limited white noise
  // (std = sqrt(power/sample_time)). It enters the position increment, so the
  // difference quotient sees omega + n, as the seed's feedback path does.
  double noise_std_rad_s = 0.0;
  std::uint64_t noise_seed = 1;
};

struct WheelReading {
  std::int64_t counts = 0;
  double position_rad = 0.0;       // from counts
  double velocity_rad_s = 0.0;     // difference quotient of counts over the tick
  double applied_voltage_v = 0.0;  // after PWM quantization and saturation
  double true_velocity_rad_s = 0.0;
  double true_position_rad = 0.0;
};

class DiffDrivePlant {
 public:
  explicit DiffDrivePlant(const PlantParams& params);

  // Holds the requested voltages for one sample period and advances to the next tick.
  void step(const PerWheel<double>& requested_v);

  std::uint64_t tick() const { return tick_; }
  std::int64_t stamp_ns() const { return static_cast<std::int64_t>(tick_) * period_ns_; }
  std::int64_t period_ns() const { return period_ns_; }
  const WheelReading& reading(Side side) const { return readings_[side]; }
  const Pose2D& true_pose() const { return pose_; }

 private:
  PlantParams params_;
  std::int64_t period_ns_;
  std::uint64_t tick_ = 0;
  PerWheel<MotorState> motors_;
  PerWheel<WheelReading> readings_;
  Pose2D pose_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_;
};

}  // namespace ddsbot::core
