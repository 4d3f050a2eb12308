#include "commands/sweep_metrics.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

#include "ddsbot_recording_files/recording.hpp"

namespace ddsbot::launcher {

namespace {

using core::Side;

recording::Recording trace(const std::string& dir, const std::string& name) {
  return recording::read_recording(dir + "/" + name + ".csv");
}

double wrapped(double angle_rad) {
  angle_rad = std::remainder(angle_rad, 2.0 * M_PI);
  return angle_rad == -M_PI ? M_PI : angle_rad;
}

// The plant's tick k joined with the controller's answer to state k, in the
// rows sysid::step_metrics reads (as predict_closed_loop makes them).
sysid::WheelPrediction wheel_rows(const recording::Recording& plant,
                                  const recording::Recording& controller, Side side) {
  const std::string prefix = core::name(side);
  std::map<long long, std::size_t> answer;  // state seq -> controller row
  const auto& seq = controller.at("state_seq");
  for (std::size_t i = 0; i < seq.size(); ++i) answer[std::llround(seq[i])] = i;
  const auto& reference = controller.at("reference_rad_s");
  const auto& voltage = controller.at("voltage_v");
  const auto& tick = plant.at("tick");
  const auto& t = plant.at("t_s");
  const auto& true_speed = plant.at(prefix + "_true_rad_s");
  const auto& applied = plant.at(prefix + "_applied_v");
  sysid::WheelPrediction w;
  double last_reference = 0.0;
  for (std::size_t k = 0; k < tick.size(); ++k) {
    const auto found = answer.find(std::llround(tick[k]));
    const bool answered = found != answer.end();
    if (answered) last_reference = reference[found->second];
    w.t_s.push_back(t[k]);
    w.setpoint_rad_s.push_back(last_reference);
    w.velocity_rad_s.push_back(std::numeric_limits<double>::quiet_NaN());
    w.true_velocity_rad_s.push_back(true_speed[k]);
    w.command_v.push_back(answered ? voltage[found->second] : 0.0);
    w.applied_v.push_back(applied[k]);
  }
  return w;
}

}  // namespace

RunMetrics metrics_from_traces(const std::string& trace_dir, double battery_v) {
  const recording::Recording plant = trace(trace_dir, "plant");
  RunMetrics out;
  for (Side side : core::kSides) {
    const recording::Recording controller =
        trace(trace_dir, std::string("controller_") + core::name(side));
    out.wheels[side] = sysid::step_metrics(wheel_rows(plant, controller, side), battery_v);
  }
  const recording::Recording odometry = trace(trace_dir, "odometry");
  const auto& odometry_seq = odometry.at("seq");
  if (odometry_seq.empty()) return out;
  const long long last = std::llround(odometry_seq.back());
  const auto& tick = plant.at("tick");
  for (std::size_t k = tick.size(); k-- > 0;) {
    if (std::llround(tick[k]) != last) continue;
    const std::size_t o = odometry_seq.size() - 1;
    out.pose_error_m = std::hypot(odometry.at("x_m")[o] - plant.at("x_m")[k],
                                  odometry.at("y_m")[o] - plant.at("y_m")[k]);
    out.heading_error_rad = wrapped(odometry.at("phi_rad")[o] - plant.at("phi_rad")[k]);
    break;
  }
  return out;
}

RunMetrics metrics_from_prediction(const sysid::Prediction& prediction) {
  RunMetrics out;
  for (Side side : core::kSides) out.wheels[side] = prediction.wheels[side].metrics;
  return out;
}

}  // namespace ddsbot::launcher
