// The core's per-tick costs: what one simulated or controlled tick spends
// before any middleware is involved.
#include <benchmark/benchmark.h>

#include "ddsbot_core/diff_drive_plant.hpp"
#include "ddsbot_core/odometry.hpp"
#include "ddsbot_core/schedule.hpp"
#include "ddsbot_core/wheel_control_loop.hpp"

namespace {

using ddsbot::core::Side;

void BM_PlantStep(benchmark::State& state) {
  ddsbot::core::PlantParams params;
  params.ground_truth_substeps = static_cast<int>(state.range(0));
  params.noise_std_rad_s = 0.1;
  ddsbot::core::DiffDrivePlant plant(params);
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
  ddsbot::core::WheelControlLoopParams params;
  params.controller.ki_v_per_rad = 1.0;
  ddsbot::core::WheelControlLoop loop(
      params, ddsbot::core::DiffDriveKinematics(0.035, 0.2),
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
  ddsbot::core::Odometry odometry(ddsbot::core::OdometryParams{});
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

}  // namespace
