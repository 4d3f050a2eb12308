#include "ddsbot_core/diff_drive_plant.hpp"

#include <cmath>

#include "ddsbot_core/encoder.hpp"

namespace ddsbot::core {

DiffDrivePlant::DiffDrivePlant(const RobotParams& robot, const SimulationParams& simulation)
    : robot_(robot),
      substeps_(simulation.ground_truth_substeps > 0 ? simulation.ground_truth_substeps : 1),
      noise_std_rad_s_(simulation.noise.std_rad_s()),
      period_ns_(robot.sample_period_ns()),
      rng_(simulation.noise.seed),
      noise_(0.0, 1.0) {}

void DiffDrivePlant::step(const PerWheel<double>& requested_v) {
  const double dt_s = robot_.sample_period_s;
  const double sub_dt_s = dt_s / substeps_;

  PerWheel<double> applied_v;
  PerWheel<double> noise_rad_s;
  for (Side side : kSides) {
    applied_v[side] = applied_voltage(requested_v[side], robot_.pwm);
    noise_rad_s[side] = noise_std_rad_s_ > 0.0 ? noise_std_rad_s_ * noise_(rng_) : 0.0;
  }

  // The wheels' ZOH solution composes exactly over substeps; the substeps only
  // serve the pose, whose path is not a constant-curvature arc within a tick.
  for (int i = 0; i < substeps_; ++i) {
    PerWheel<double> travel_m;
    for (Side side : kSides) {
      const MotorState before = motors_[side];
      motors_[side] = advance_zoh(before, robot_.motors[side], applied_v[side], sub_dt_s);
      motors_[side].position_rad += noise_rad_s[side] * sub_dt_s;
      travel_m[side] = (motors_[side].position_rad - before.position_rad) * robot_.wheel_radius_m;
    }
    const BodyDelta delta =
        body_delta(travel_m[Side::left], travel_m[Side::right], robot_.wheel_base_m);
    pose_ = integrate_pose(pose_, delta.ds_m, delta.dphi_rad, IntegrationMethod::exact);
  }

  ++tick_;
  for (Side side : kSides) {
    WheelReading& reading = readings_[side];
    const std::int64_t counts = encoder_counts(motors_[side].position_rad, robot_.counts_per_rev);
    reading.velocity_rad_s = counts_to_rad(counts - reading.counts, robot_.counts_per_rev) / dt_s;
    reading.counts = counts;
    reading.position_rad = counts_to_rad(counts, robot_.counts_per_rev);
    reading.applied_voltage_v = applied_v[side];
    reading.true_velocity_rad_s = motors_[side].velocity_rad_s;
    reading.true_position_rad = motors_[side].position_rad;
  }
}

}  // namespace ddsbot::core
