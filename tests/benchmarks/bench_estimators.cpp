// The velocity-estimate RMS table: edge timing against the course's difference
// quotient on the simulated motor, at steady speeds, with an ideal encoder
// and with one channel 0.1 count late, edge times in whole ns and in the
// AVR's 4 us micros() steps. A measurement, never a test.
#include <cstdint>
#include <cstdio>

#include "estimator_trial.hpp"
#include "seed_robot.hpp"

int main() {
  using namespace ddsbot::core;
  const RobotParams robot = ddsbot::testing::seed_robot();
  std::printf("%-9s %-8s %-10s %12s %12s %9s\n", "speed", "phase", "edge time", "difference",
              "edge timing", "ratio");
  std::printf("%-9s %-8s %-10s %12s %12s %9s\n", "[rad/s]", "[count]", "resolution", "RMS [rad/s]",
              "RMS [rad/s]", "");
  for (std::int64_t resolution_ns : {std::int64_t{1}, std::int64_t{4000}}) {
    for (double phase : {0.0, 0.1}) {
      for (double target : {0.2, 1.0, 5.0}) {
        SimulationParams simulation;
        simulation.ground_truth_substeps = 20;
        simulation.quadrature_phase_error = phase;
        const EstimatorTrial d = run_estimator_trial(
            robot, simulation, VelocityEstimatorKind::difference, target, 20.0, resolution_ns);
        const EstimatorTrial e = run_estimator_trial(
            robot, simulation, VelocityEstimatorKind::edge_timing, target, 20.0, resolution_ns);
        std::printf("%-9.3f %-8.1f %-10s %12.5f %12.6f %9.0f\n", d.speed_rad_s, phase,
                    resolution_ns == 1 ? "1 ns" : "4 us", d.rms_error_rad_s, e.rms_error_rad_s,
                    d.rms_error_rad_s / e.rms_error_rad_s);
      }
    }
  }
}
