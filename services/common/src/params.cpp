#include "ddsbot_common/params.hpp"

#include <cmath>

namespace ddsbot::params {

core::MotorParams motor(const config::RobotConfig& robot, core::Side side) {
  const config::MotorConfig& m = side == core::Side::left ? robot.left : robot.right;
  return core::MotorParams{m.gain_rad_per_v_s, m.sigma_per_s};
}

core::PlantParams plant(const config::Config& config) {
  const config::RobotConfig& robot = config.robot;
  core::PlantParams p;
  for (core::Side side : core::kSides) p.motors[side] = motor(robot, side);
  p.pwm = core::PwmParams{robot.battery_v, robot.pwm_max};
  p.wheel_radius_m = robot.wheel_radius_m;
  p.wheel_base_m = robot.wheel_base_m;
  p.counts_per_rev = robot.counts_per_rev;
  p.sample_period_s = robot.sample_period_s;
  p.ground_truth_substeps = config.plant.ground_truth_substeps;
  const config::NoiseConfig& noise = config.plant.noise;
  p.noise_std_rad_s = noise.enabled ? std::sqrt(noise.power / noise.sample_time_s) : 0.0;
  p.noise_seed = noise.seed;
  return p;
}

core::DiffDriveKinematics kinematics(const config::RobotConfig& robot) {
  return core::DiffDriveKinematics(robot.wheel_radius_m, robot.wheel_base_m);
}

core::WheelControlLoopParams wheel_loop(const config::Config& config, core::Side side) {
  const config::ControllerConfig& c = config.controller;
  core::WheelControlLoopParams p;
  p.side = side;
  switch (c.setpoint_source) {
    case config::SetpointSource::any:
      p.source = core::ReferenceSource::any;
      break;
    case config::SetpointSource::wheel:
      p.source = core::ReferenceSource::wheel;
      break;
    case config::SetpointSource::body:
      p.source = core::ReferenceSource::body;
      break;
  }
  p.reference_timeout_s = c.setpoint_timeout_s;
  p.controller.kp_v_s_per_rad = c.kp_v_s_per_rad;
  p.controller.ki_v_per_rad = c.ki_v_per_rad;
  p.controller.feedforward_v_s_per_rad =
      c.feedforward ? 1.0 / motor(config.robot, side).gain_rad_per_v_s : 0.0;
  p.controller.limit_v = config.robot.battery_v;
  // Only the lockstep plant waits for every answer; real hardware never does.
  p.wait_for_reference =
      config.mode == config::Mode::simulated && config.plant.clock == config::PlantClock::lockstep;
  return p;
}

core::OdometryParams odometry(const config::Config& config) {
  core::OdometryParams p;
  p.wheel_radius_m = config.robot.wheel_radius_m;
  p.wheel_base_m = config.robot.wheel_base_m;
  p.counts_per_rev = config.robot.counts_per_rev;
  p.method = config.odometry.method == config::OdometryMethod::euler
                 ? core::IntegrationMethod::euler
                 : core::IntegrationMethod::exact;
  return p;
}

namespace {
core::SegmentKind segment_kind(config::SegmentType type) {
  switch (type) {
    case config::SegmentType::hold:
      return core::SegmentKind::hold;
    case config::SegmentType::step:
      return core::SegmentKind::step;
    case config::SegmentType::ramp:
      return core::SegmentKind::ramp;
    case config::SegmentType::square:
      return core::SegmentKind::square;
    case config::SegmentType::straight:
      return core::SegmentKind::straight;
    case config::SegmentType::arc:
      return core::SegmentKind::arc;
    case config::SegmentType::spin:
      return core::SegmentKind::spin;
    case config::SegmentType::stop:
      return core::SegmentKind::stop;
  }
  return core::SegmentKind::stop;
}
}  // namespace

std::vector<core::Segment> segments(const config::ScenarioConfig& scenario) {
  std::vector<core::Segment> out;
  for (const config::SegmentConfig& s : scenario.segments) {
    core::Segment seg;
    seg.kind = segment_kind(s.type);
    seg.duration_s = s.duration_s;
    seg.velocity_rad_s = s.velocity_rad_s;
    seg.from_rad_s = s.from_rad_s;
    seg.to_rad_s = s.to_rad_s;
    seg.low_rad_s = s.low_rad_s;
    seg.high_rad_s = s.high_rad_s;
    seg.period_s = s.period_s;
    seg.speed_m_s = s.speed_m_s;
    seg.angular_rad_s = s.angular_rad_s;
    out.push_back(seg);
  }
  return out;
}

double p_steady_state_fraction(const config::Config& config, core::Side side) {
  const double loop_gain =
      motor(config.robot, side).gain_rad_per_v_s * config.controller.kp_v_s_per_rad;
  return loop_gain / (1.0 + loop_gain);
}

}  // namespace ddsbot::params
