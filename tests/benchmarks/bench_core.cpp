// The core's per-tick costs: what one simulated or controlled tick spends
// before any middleware is involved.
#include <benchmark/benchmark.h>

#include "ddsbot_core/cyclic_clock.hpp"
#include "ddsbot_core/diff_drive_plant.hpp"
#include "ddsbot_core/latency_histogram.hpp"
#include "ddsbot_core/odometry.hpp"
#include "ddsbot_core/schedule.hpp"
#include "ddsbot_core/wheel_control_loop.hpp"
#include "seed_robot.hpp"

namespace {

using ddsbot::core::Side;

ddsbot::core::RobotParams robot() { return ddsbot::testing::seed_robot(); }

void BM_PlantStep(benchmark::State& state) {
  ddsbot::core::SimulationParams simulation;
  simulation.ground_truth_substeps = static_cast<int>(state.range(0));
  simulation.noise = {true, 1e-4, 0.01, 1};  // std 0.1 rad/s
  ddsbot::core::DiffDrivePlant plant(robot(), simulation);
  ddsbot::core::PerWheel<double> volts;
  volts[Side::left] = 2.0;
  volts[Side::right] = 2.5;
  for (auto _ : state) {
    plant.step(volts);
    benchmark::DoNotOptimize(plant.true_pose());
  }
}
BENCHMARK(BM_PlantStep)->Arg(1)->Arg(20);

void BM_WheelControlLoop(benchmark::State& state) {
  ddsbot::core::ControllerSettings settings;
  settings.kp_v_s_per_rad = 2.0;
  settings.ki_v_per_rad = 1.0;
  settings.setpoint_timeout_s = 0.5;
  ddsbot::core::WheelControlLoop loop(
      ddsbot::core::wheel_loop_params(robot(), settings, Side::left, false),
      ddsbot::core::DiffDriveKinematics(robot()),
      std::make_unique<ddsbot::core::DifferenceQuotientEstimator>());
  std::uint64_t seq = 0;
  for (auto _ : state) {
    const std::int64_t stamp_ns = static_cast<std::int64_t>(seq) * 10'000'000;
    loop.on_wheel_setpoint(stamp_ns, 1.0);
    loop.on_state({seq, stamp_ns, 0.008 * static_cast<double>(seq)});
    benchmark::DoNotOptimize(loop.next_command());
    ++seq;
  }
}
BENCHMARK(BM_WheelControlLoop);

void BM_OdometryUpdate(benchmark::State& state) {
  ddsbot::core::Odometry odometry(robot(), ddsbot::core::IntegrationMethod::exact);
  std::int64_t left = 0;
  std::int64_t right = 0;
  for (auto _ : state) {
    left += 4;
    right += 5;
    odometry.update(left, right, 0.01);
    benchmark::DoNotOptimize(odometry.pose());
  }
}
BENCHMARK(BM_OdometryUpdate);

void BM_LatencyHistogramRecord(benchmark::State& state) {
  ddsbot::core::LatencyHistogram histogram;
  std::int64_t value = 1;
  for (auto _ : state) {
    value = (value * 1103515245 + 12345) % 10'000'000;  // spread over 0..10 ms
    histogram.record(value);
  }
  benchmark::DoNotOptimize(histogram.quantile_ns(0.99));
}
BENCHMARK(BM_LatencyHistogramRecord);

}  // namespace
