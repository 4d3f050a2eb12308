#include "estimator_trial.hpp"

#include <cmath>

namespace ddsbot::core {

EstimatorTrial run_estimator_trial(const RobotParams& robot, const SimulationParams& simulation,
                                   VelocityEstimatorKind kind, double target_rad_s, double seconds,
                                   std::int64_t edge_resolution_ns) {
  DiffDrivePlant plant(robot, simulation);
  const auto estimator = make_velocity_estimator(kind, robot.counts_per_rev);
  PerWheel<double> volts;
  volts[Side::left] = target_rad_s / robot.motors[Side::left].gain_rad_per_v_s;
  const auto ticks = static_cast<int>(seconds / robot.sample_period_s);
  double sum_sq = 0.0;
  int scored = 0;
  for (int k = 1; k <= ticks; ++k) {
    plant.step(volts);
    const WheelReading& r = plant.reading(Side::left);
    const std::int64_t edge_ns = r.last_edge_stamp_ns / edge_resolution_ns * edge_resolution_ns;
    const WheelStateSample sample{plant.tick(), plant.stamp_ns(),   r.position_rad, r.counts,
                                  edge_ns,      r.last_edge_counts, r.edges};
    const auto estimate = estimator->update(sample);
    if (k < ticks / 4 || !estimate) continue;
    const double error = *estimate - r.true_velocity_rad_s;
    sum_sq += error * error;
    ++scored;
  }
  const double applied = applied_voltage(volts[Side::left], robot.pwm);
  return EstimatorTrial{robot.motors[Side::left].gain_rad_per_v_s * applied,
                        scored > 0 ? std::sqrt(sum_sq / scored) : NAN};
}

}  // namespace ddsbot::core
