// System identification and design costs, as `ddsbot sysid` and `ddsbot
// design` spend them: identifying one wheel's 3 s step (4 s of data at
// 100 Hz, the course's noise; goal under 50 ms) and predicting the closed-loop
// step once (400 ticks of plant and both controllers).
#include <benchmark/benchmark.h>

#include "ddsbot_identification/identify.hpp"
#include "ddsbot_identification/predict.hpp"
#include "seed_robot.hpp"
#include "step_data.hpp"

namespace {

using ddsbot::core::Side;

void BM_IdentifyStep(benchmark::State& state) {
  ddsbot::testing::StepRun run;
  run.command_delay_s = 0.002;
  const ddsbot::sysid::WheelSeries series =
      ddsbot::sysid::wheel_series(ddsbot::testing::record_step(run), Side::left);
  for (auto _ : state) benchmark::DoNotOptimize(ddsbot::sysid::identify(series));
}
BENCHMARK(BM_IdentifyStep)->Unit(benchmark::kMillisecond);

void BM_PredictCourseStep(benchmark::State& state) {
  const ddsbot::core::RobotParams robot = ddsbot::testing::seed_robot();
  ddsbot::core::ControllerSettings settings;
  settings.kp_v_s_per_rad = 2.0;
  settings.setpoint_timeout_s = 0.5;
  ddsbot::core::SimulationParams simulation;
  simulation.ground_truth_substeps = 20;
  simulation.noise = {true, 1e-4, 0.01, 1};
  const auto segments = ddsbot::sysid::seed_step_segments();
  for (auto _ : state) {
    benchmark::DoNotOptimize(ddsbot::sysid::predict_closed_loop(
        robot, robot.motors, settings, simulation, segments, ddsbot::sysid::kCourseStepDuration_s));
  }
}
BENCHMARK(BM_PredictCourseStep)->Unit(benchmark::kMillisecond);

}  // namespace
