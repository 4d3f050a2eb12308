#include "step_data.hpp"

#include <string>
#include <vector>

#include "ddsbot_recording_files/columns.hpp"
#include "seed_robot.hpp"

namespace ddsbot::testing {

recording::Recording record_step(const StepRun& run) {
  core::RobotParams robot = seed_robot();
  robot.motors = run.motors;
  robot.pwm.battery_v = run.battery_v;
  core::SimulationParams simulation;
  simulation.ground_truth_substeps = 1;
  simulation.noise = {run.noise, 1e-4, 0.01, run.seed};
  simulation.command_delay_s = run.command_delay_s;
  core::DiffDrivePlant plant(robot, simulation);

  namespace col = recording::column;
  std::vector<double> t;
  core::PerWheel<std::vector<double>> voltage, position, velocity, counts;
  const auto take = [&] {
    t.push_back(core::to_s(plant.stamp_ns()));
    for (core::Side side : core::kSides) {
      const core::WheelReading& r = plant.reading(side);
      voltage[side].push_back(r.applied_voltage_v);
      position[side].push_back(r.position_rad);
      velocity[side].push_back(r.velocity_rad_s);
      counts[side].push_back(static_cast<double>(r.counts));
    }
  };
  take();
  const std::uint64_t ticks = core::ticks_in(run.duration_s, robot.sample_period_ns());
  while (plant.tick() < ticks) {
    const double now_s = core::to_s(plant.stamp_ns());
    const double v = now_s >= run.on_s - 1e-9 && now_s < run.off_s - 1e-9 ? run.step_v : 0.0;
    plant.step({{v, v}});
    take();
  }
  recording::Recording out;
  out.add(col::kTime, t);
  for (core::Side side : core::kSides) {
    out.add(col::wheel(side, col::kVoltage), voltage[side]);
    out.add(col::wheel(side, col::kPosition), position[side]);
    out.add(col::wheel(side, col::kVelocity), velocity[side]);
    out.add(col::wheel(side, col::kCounts), counts[side]);
  }
  return out;
}

}  // namespace ddsbot::testing
