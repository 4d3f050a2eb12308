#include "ddsbot_identification/predict.hpp"

#include <cmath>
#include <limits>

#include "ddsbot_recording_files/columns.hpp"

namespace ddsbot::sysid {

namespace {

core::WheelStateSample to_sample(const core::WheelReading& r, std::uint64_t tick,
                                 std::int64_t stamp_ns) {
  // As convert::to_core(convert::to_msg(reading, tick, stamp)) in the services.
  return core::WheelStateSample{
      tick, stamp_ns, r.position_rad, r.counts, r.last_edge_stamp_ns, r.last_edge_counts, r.edges};
}

}  // namespace

std::vector<core::Segment> seed_step_segments() {
  core::Segment hold;
  hold.kind = core::SegmentKind::hold;
  hold.duration_s = 1.0;
  core::Segment step;
  step.kind = core::SegmentKind::step;
  step.duration_s = 3.0;
  step.velocity_rad_s = 1.0;
  return {hold, step};
}

// The lockstep graph, tick k (plant_node.cpp, scenario_node.cpp,
// controller_node.cpp): the plant publishes state k stamped k*period; the
// scenario has published the reference stamped k*period (at start for k = 0,
// else on seeing state k-1), and the controller answers state k with the
// newest reference stamped at or before it; the plant holds that answer for
// tick k -> k+1. The last tick is answered too.
Prediction predict_closed_loop(const core::RobotParams& robot_model,
                               const core::PerWheel<core::MotorParams>& true_motors,
                               const core::ControllerSettings& settings,
                               const core::SimulationParams& simulation,
                               const std::vector<core::Segment>& segments, double duration_s) {
  // As the plant node builds it: the config's robot, and the true motors in
  // the simulation section (they win over any the caller's simulation has).
  core::SimulationParams plant_simulation = simulation;
  plant_simulation.true_motors = true_motors;
  core::DiffDrivePlant plant(robot_model, plant_simulation);
  const core::Schedule schedule(segments);
  const core::DiffDriveKinematics kinematics(robot_model);
  core::VelocityEstimatorKind estimator = settings.velocity_estimator;
  if (estimator == core::VelocityEstimatorKind::automatic) {
    estimator = core::VelocityEstimatorKind::difference;
  }
  std::vector<core::WheelControlLoop> loops;
  for (core::Side side : core::kSides) {
    loops.emplace_back(core::wheel_loop_params(robot_model, settings, side, true), kinematics,
                       core::make_velocity_estimator(estimator, robot_model.counts_per_rev));
  }

  Prediction out;
  const std::uint64_t last_tick = core::ticks_in(duration_s, plant.period_ns());
  for (std::uint64_t tick = 0;; ++tick) {
    const std::int64_t stamp_ns = plant.stamp_ns();
    const core::ScheduledReference ref = schedule.at(core::to_s(stamp_ns));
    core::PerWheel<double> command_v;
    for (core::Side side : core::kSides) {
      core::WheelControlLoop& loop = loops[core::index(side)];
      if (ref.is_body) {
        loop.on_body_command(stamp_ns, ref.twist);
      } else if (ref.is_voltage) {
        loop.on_wheel_voltage(stamp_ns, ref.voltage_v);
      } else {
        loop.on_wheel_setpoint(stamp_ns, ref.wheel_rad_s);
      }
      const core::WheelReading& reading = plant.reading(side);
      loop.on_state(to_sample(reading, tick, stamp_ns));
      const auto command = loop.next_command();
      command_v[side] = command ? command->voltage_v : 0.0;

      WheelPrediction& w = out.wheels[side];
      w.t_s.push_back(core::to_s(stamp_ns));
      w.setpoint_rad_s.push_back(command ? command->reference_rad_s : 0.0);
      const bool measured = command && (command->reason == core::CommandReason::control ||
                                        command->reason == core::CommandReason::open_loop);
      w.velocity_rad_s.push_back(measured ? command->measured_rad_s
                                          : std::numeric_limits<double>::quiet_NaN());
      w.true_velocity_rad_s.push_back(reading.true_velocity_rad_s);
      w.command_v.push_back(command_v[side]);
      w.applied_v.push_back(reading.applied_voltage_v);
      w.counts.push_back(reading.counts);
    }
    if (tick >= last_tick) break;
    plant.step(command_v);
  }
  for (core::Side side : core::kSides) {
    out.wheels[side].metrics = step_metrics(out.wheels[side], robot_model.pwm.battery_v);
  }
  return out;
}

recording::Recording prediction_table(const Prediction& prediction) {
  namespace col = recording::column;
  recording::Recording out;
  out.add(col::kTime, prediction.wheels[core::Side::left].t_s);
  for (core::Side side : core::kSides) {
    const WheelPrediction& w = prediction.wheels[side];
    out.add(col::wheel(side, col::kSetpoint), w.setpoint_rad_s);
    out.add(col::wheel(side, col::kVelocity), w.velocity_rad_s);
    out.add(col::wheel(side, col::kPredictedVelocity), w.true_velocity_rad_s);
    out.add(col::wheel(side, col::kCommand), w.command_v);
    out.add(col::wheel(side, col::kVoltage), w.applied_v);
    out.add(col::wheel(side, col::kCounts), std::vector<double>(w.counts.begin(), w.counts.end()));
  }
  return out;
}

}  // namespace ddsbot::sysid
