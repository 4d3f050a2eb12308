// The simulated robot: two first-order wheels behind an 8-bit PWM, integer
// encoders, and the true pose integrated from the true wheel motion.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <random>

#include "ddsbot_core/encoder.hpp"
#include "ddsbot_core/pose.hpp"
#include "ddsbot_core/robot.hpp"

namespace ddsbot::core {

// The course's band-limited white noise on the measured speed (course §3.4).
struct NoiseParams {
  bool enabled{};
  double power{};          // Simulink's noise power
  double sample_time_s{};  // its sample time
  std::uint64_t seed{};

  // Simulink's band-limited white noise has variance power / sample time.
  double std_rad_s() const { return enabled ? std::sqrt(power / sample_time_s) : 0.0; }
};

// What the simulation adds to the robot's constants.
struct SimulationParams {
  int ground_truth_substeps{};  // pose integration steps per tick
  NoiseParams noise;
  double quadrature_phase_error{};  // counts by which one channel's edges lag the grid
  double command_delay_s{};  // a command takes effect this long after its sample, as on a link
  // The motors as they truly are, when they differ from the robot's model
  // (the controllers' constants): identification then has something to find.
  std::optional<PerWheel<MotorParams>> true_motors;
};

struct WheelReading {
  std::int64_t counts = 0;
  double position_rad = 0.0;       // from counts
  double velocity_rad_s = 0.0;     // difference quotient of counts over the tick
  double applied_voltage_v = 0.0;  // after PWM quantization and saturation
  double true_velocity_rad_s = 0.0;
  double true_position_rad = 0.0;
  std::int64_t last_edge_stamp_ns = 0;  // when the counts last changed
  std::int64_t last_edge_counts = 0;    // to what
  std::uint32_t edges = 0;              // count changes during the tick
};

class DiffDrivePlant {
 public:
  DiffDrivePlant(const RobotParams& robot, const SimulationParams& simulation);

  // Holds the requested voltages for one sample period and advances to the next tick.
  void step(const PerWheel<double>& requested_v);

  std::uint64_t tick() const { return tick_; }
  std::int64_t stamp_ns() const { return stamp_at(tick_, period_ns_); }
  std::int64_t period_ns() const { return period_ns_; }
  const WheelReading& reading(Side side) const { return readings_[side]; }
  const Pose2D& true_pose() const { return pose_; }

 private:
  // Advances both wheels and the pose by dt_s at constant voltages, in
  // `substeps` pieces, noting the wheels' encoder edges.
  void advance(const PerWheel<double>& applied_v, const PerWheel<double>& noise_rad_s, double dt_s,
               int substeps, std::int64_t start_ns);
  void note_edges(Side side, const MotorState& before, double applied_v, double noise_rad_s,
                  double dt_s, std::int64_t start_ns);
  void time_last_edge(Side side);

  // The substep in which a wheel's counts last changed, to time that edge
  // once per tick (the others' times are not needed).
  struct LastChange {
    bool pending = false;
    MotorState before;
    double applied_v = 0.0;
    double noise_rad_s = 0.0;
    double dt_s = 0.0;
    std::int64_t start_ns = 0;
    double boundary_rad = 0.0;
  };
  PerWheel<LastChange> last_change_;

  RobotParams robot_;
  QuadratureEncoder encoder_;
  int substeps_;
  std::int64_t delay_ns_;
  PerWheel<double> previous_applied_v_;
  PerWheel<std::int64_t> counts_now_;  // the encoder as the motors move
  PerWheel<std::uint32_t> edges_;
  // Velocity noise, std dev in rad/s. It enters the position increment, so
  // the difference quotient sees omega + n, as the course's feedback path does.
  double noise_std_rad_s_;
  std::int64_t period_ns_;
  std::uint64_t tick_ = 0;
  PerWheel<MotorState> motors_;
  PerWheel<WheelReading> readings_;
  Pose2D pose_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_;
};

}  // namespace ddsbot::core
