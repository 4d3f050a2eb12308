#include "config/section_readers.hpp"

#include <optional>
#include <string>
#include <vector>

#include "config/config_enums.hpp"

namespace ddsbot::config {
namespace {

void read_motor(MapReader map, MotorConfig& out) {
  map.number("gain_rad_per_v_s", out.gain_rad_per_v_s, Range::positive());
  map.number("sigma_per_s", out.sigma_per_s, Range::positive());
  map.finish();
}

void read_noise(MapReader map, NoiseConfig& out) {
  map.flag("enabled", out.enabled);
  map.number("power", out.power, Range::non_negative());
  map.number("sample_time_s", out.sample_time_s, Range::positive());
  // Parsed as a signed 64-bit integer: seeds of 2^63 and above are not worth a parser.
  map.integer("seed", out.seed, 0, std::nullopt);
  map.finish();
}

}  // namespace

void read_robot(MapReader map, RobotConfig& out) {
  // The upper bounds are sanity limits for a small differential-drive robot:
  // a value beyond them is almost certainly a unit mistake (mm for m, ...).
  map.number("wheel_radius_m", out.wheel_radius_m, Range::positive(1.0));
  map.number("wheel_base_m", out.wheel_base_m, Range::positive(5.0));
  map.integer("counts_per_rev", out.counts_per_rev, 1, 1000000);
  map.number("battery_v", out.battery_v, Range::positive(48.0));
  map.integer("pwm_max", out.pwm_max, 1, 65535);
  map.number("sample_period_s", out.sample_period_s, Range::positive(1.0));
  MapReader motors = map.map("motors");
  read_motor(motors.map("left"), out.left);
  read_motor(motors.map("right"), out.right);
  motors.finish();
  map.finish();
}

void read_plant(MapReader map, PlantConfig& out) {
  map.choice("clock", out.clock, enum_names<PlantClock>());
  map.number("lockstep_timeout_s", out.lockstep_timeout_s, Range::positive());
  map.number("command_timeout_s", out.command_timeout_s, Range::positive());
  map.number("startup_timeout_s", out.startup_timeout_s, Range::positive());
  map.integer("ground_truth_substeps", out.ground_truth_substeps, 1, 10000);
  read_noise(map.map("noise"), out.noise);
  map.finish();
}

void read_controller(MapReader map, ControllerConfig& out) {
  map.number("kp_v_s_per_rad", out.kp_v_s_per_rad, Range::non_negative());
  map.number("ki_v_per_rad", out.ki_v_per_rad, Range::non_negative());
  map.flag("feedforward", out.feedforward);
  map.number("setpoint_timeout_s", out.setpoint_timeout_s, Range::positive());
  map.choice("setpoint_source", out.setpoint_source, enum_names<SetpointSource>());
  // A string rather than an enum in Config so that new estimators need no
  // struct change; the loader still rejects names that do not exist yet.
  static const std::vector<std::string> estimators{"difference"};
  if (auto v = map.get("velocity_estimator")) {
    if (auto i = v->one_of(estimators)) out.velocity_estimator = estimators[*i];
  }
  map.finish();
}

void read_odometry(MapReader map, OdometryConfig& out) {
  map.choice("method", out.method, enum_names<OdometryMethod>());
  map.finish();
}

void read_run(MapReader map, RunConfig& out) {
  map.number("duration_s", out.duration_s, Range::positive());
  map.text("trace_dir", out.trace_dir);
  map.finish();
}

void read_dds(MapReader map, int& domain_id) {
  // 232 is the largest domain id the RTPS port mapping allows with default ports.
  map.integer("domain_id", domain_id, 0, 232);
  map.finish();
}

}  // namespace ddsbot::config
