#include "ddsbot_core/diff_drive_plant.hpp"

#include <algorithm>
#include <cmath>

#include "ddsbot_core/encoder.hpp"

namespace ddsbot::core {

namespace {

// The plant moves the true motors; everything else is the robot's.
RobotParams as_simulated(RobotParams robot, const SimulationParams& simulation) {
  if (simulation.true_motors) robot.motors = *simulation.true_motors;
  return robot;
}

}  // namespace

DiffDrivePlant::DiffDrivePlant(const RobotParams& robot, const SimulationParams& simulation)
    : robot_(as_simulated(robot, simulation)),
      encoder_{robot.counts_per_rev, simulation.quadrature_phase_error},
      substeps_(simulation.ground_truth_substeps > 0 ? simulation.ground_truth_substeps : 1),
      delay_ns_(to_ns(simulation.command_delay_s)),
      noise_std_rad_s_(simulation.noise.std_rad_s()),
      period_ns_(robot.sample_period_ns()),
      rng_(simulation.noise.seed),
      noise_(0.0, 1.0) {}

void DiffDrivePlant::step(const PerWheel<double>& requested_v) {
  const double dt_s = robot_.sample_period_s;
  const std::int64_t start_ns = stamp_ns();

  PerWheel<double> applied_v;
  PerWheel<double> noise_rad_s;
  for (Side side : kSides) {
    applied_v[side] = applied_voltage(requested_v[side], robot_.pwm);
    noise_rad_s[side] = noise_std_rad_s_ > 0.0 ? noise_std_rad_s_ * noise_(rng_) : 0.0;
    edges_[side] = 0;
  }
  if (delay_ns_ > 0) {
    // The previous command holds until the new one arrives, as on the link.
    const double delay_s = to_s(delay_ns_);
    const int before = std::max(1, static_cast<int>(std::lround(substeps_ * delay_s / dt_s)));
    advance(previous_applied_v_, noise_rad_s, delay_s, before, start_ns);
    advance(applied_v, noise_rad_s, dt_s - delay_s, std::max(1, substeps_ - before),
            start_ns + delay_ns_);
  } else {
    advance(applied_v, noise_rad_s, dt_s, substeps_, start_ns);
  }
  previous_applied_v_ = applied_v;
  for (Side side : kSides) time_last_edge(side);

  ++tick_;
  for (Side side : kSides) {
    WheelReading& reading = readings_[side];
    const std::int64_t counts = counts_now_[side];
    reading.velocity_rad_s = counts_to_rad(counts - reading.counts, robot_.counts_per_rev) / dt_s;
    reading.counts = counts;
    reading.position_rad = counts_to_rad(counts, robot_.counts_per_rev);
    reading.applied_voltage_v = applied_v[side];
    reading.true_velocity_rad_s = motors_[side].velocity_rad_s;
    reading.true_position_rad = motors_[side].position_rad;
    reading.edges = edges_[side];
  }
}

void DiffDrivePlant::advance(const PerWheel<double>& applied_v, const PerWheel<double>& noise_rad_s,
                             double dt_s, int substeps, std::int64_t start_ns) {
  const double sub_dt_s = dt_s / substeps;
  // The wheels' ZOH solution composes exactly over substeps; the substeps only
  // serve the pose, whose path is not a constant-curvature arc within a tick,
  // and the encoder edges' times.
  for (int i = 0; i < substeps; ++i) {
    PerWheel<double> travel_m;
    for (Side side : kSides) {
      const MotorState before = motors_[side];
      motors_[side] = advance_zoh(before, robot_.motors[side], applied_v[side], sub_dt_s);
      motors_[side].position_rad += noise_rad_s[side] * sub_dt_s;
      travel_m[side] = (motors_[side].position_rad - before.position_rad) * robot_.wheel_radius_m;
      note_edges(side, before, applied_v[side], noise_rad_s[side], sub_dt_s,
                 start_ns + to_ns(i * sub_dt_s));
    }
    const BodyDelta delta =
        body_delta(travel_m[Side::left], travel_m[Side::right], robot_.wheel_base_m);
    pose_ = integrate_pose(pose_, delta.ds_m, delta.dphi_rad, IntegrationMethod::exact);
  }
}

void DiffDrivePlant::note_edges(Side side, const MotorState& before, double applied_v,
                                double noise_rad_s, double dt_s, std::int64_t start_ns) {
  const std::int64_t counts = encoder_.counts(motors_[side].position_rad);
  const std::int64_t was = counts_now_[side];
  if (counts == was) return;
  edges_[side] += static_cast<std::uint32_t>(counts > was ? counts - was : was - counts);
  counts_now_[side] = counts;
  // The edge last crossed: the new count's start going up, the old one's going down.
  last_change_[side] = LastChange{true,
                                  before,
                                  applied_v,
                                  noise_rad_s,
                                  dt_s,
                                  start_ns,
                                  encoder_.boundary_rad(counts > was ? counts : was)};
}

void DiffDrivePlant::time_last_edge(Side side) {
  LastChange& change = last_change_[side];
  if (!change.pending) return;
  change.pending = false;
  const double t_s = crossing_time_s(change.before, robot_.motors[side], change.applied_v,
                                     change.dt_s, change.boundary_rad, change.noise_rad_s);
  readings_[side].last_edge_stamp_ns = change.start_ns + to_ns(t_s);
  readings_[side].last_edge_counts = counts_now_[side];
}

}  // namespace ddsbot::core
