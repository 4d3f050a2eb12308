// The validated configuration of a whole ddsbot graph, as plain structs with
// defaults. Every service loads the same file through load_config(), so the
// robot constants are written once (in the file named by `robot:`) and read by
// every process.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ddsbot::config {

struct MotorConfig {
  double gain_rad_per_v_s = 2.2;  // K: DC gain, rad/(V*s)
  double sigma_per_s = 5.0;       // sigma: 1 / time constant, 1/s
};

// Robot constants: the physical robot, shared by every service.
struct RobotConfig {
  double wheel_radius_m = 0.035;  // placeholder: measure your wheels
  double wheel_base_m = 0.20;     // placeholder: measure wheel-to-wheel contact distance
  int counts_per_rev = 3200;      // encoder counts per wheel revolution
  double battery_v = 7.8;         // battery voltage, V
  int pwm_max = 255;              // PWM resolution: analogWrite's full scale
  double sample_period_s = 0.01;  // control and encoder sample period, s
  MotorConfig left;
  MotorConfig right;
};

enum class Mode { simulated, hardware };
enum class PlantClock { lockstep, realtime };

struct NoiseConfig {
  bool enabled = false;
  double power = 1e-4;          // Simulink band-limited white noise power
  double sample_time_s = 0.01;  // its sample time; std dev = sqrt(power / sample_time_s)
  std::uint64_t seed = 1;
};

struct PlantConfig {
  PlantClock clock = PlantClock::lockstep;
  double lockstep_timeout_s = 5.0;  // wall clock: a command missing longer is an error
  double command_timeout_s = 0.05;  // realtime: older commands are replaced by 0 V (message time)
  double startup_timeout_s = 20.0;  // wall clock: how long to wait for every service to be ready
  int ground_truth_substeps = 20;   // pose integration substeps per tick
  NoiseConfig noise;
};

enum class SetpointSource { any, wheel, body };

struct ControllerConfig {
  double kp_v_s_per_rad = 2.0;      // K*Kp = 4.4 >= 4: steady state within 20 % (seed 3.4)
  double ki_v_per_rad = 0.0;        // integral gain; 0 disables the integrator
  bool feedforward = false;         // add u_ff = setpoint / K
  double setpoint_timeout_s = 0.5;  // older setpoints command 0 V (message time)
  SetpointSource setpoint_source = SetpointSource::any;
  std::string velocity_estimator = "difference";  // only "difference" exists so far
};

enum class OdometryMethod { exact, euler };

struct OdometryConfig {
  OdometryMethod method = OdometryMethod::exact;
};

enum class SegmentType { hold, step, ramp, square, straight, arc, spin, stop };

// One scenario segment. Wheel segments (hold, step, ramp, square) publish wheel
// velocity setpoints; path segments (straight, arc, spin, stop) publish body commands.
struct SegmentConfig {
  SegmentType type = SegmentType::hold;
  double duration_s = 1.0;
  double velocity_rad_s = 0.0;  // hold, step: both wheels
  double from_rad_s = 0.0;      // ramp start
  double to_rad_s = 0.0;        // ramp end
  double low_rad_s = 0.0;       // square wave levels
  double high_rad_s = 1.0;
  double period_s = 1.0;       // square wave period
  double speed_m_s = 0.0;      // straight, arc: forward speed
  double angular_rad_s = 0.0;  // arc, spin: yaw rate, counter-clockwise positive
};

struct ScenarioConfig {
  std::vector<SegmentConfig> segments;
};

enum class RestartPolicy { never, on_failure };

struct ServiceSpec {
  std::string name;               // unique, e.g. "controller_left"
  std::string executable;         // program name, looked up next to the launcher first
  std::vector<std::string> args;  // extra arguments after --config/--name
  RestartPolicy restart = RestartPolicy::never;
  int max_restarts = 3;
  double backoff_s = 0.2;            // first restart delay; doubles on each restart
  std::optional<Mode> only_in_mode;  // started only in this mode, if set
};

struct RunConfig {
  double duration_s = 14.0;  // simulated seconds for `launch --duration` default
  std::string trace_dir;     // empty: no CSV traces
};

struct Config {
  std::string path;  // the file that was loaded
  Mode mode = Mode::simulated;
  int domain_id = 0;  // DDSBOT_DOMAIN_ID in the environment overrides it
  RobotConfig robot;
  PlantConfig plant;
  ControllerConfig controller;
  OdometryConfig odometry;
  ScenarioConfig scenario;
  RunConfig run;
  std::vector<ServiceSpec> services;
};

}  // namespace ddsbot::config
