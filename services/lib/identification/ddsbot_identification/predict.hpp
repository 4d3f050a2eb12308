// What a controller will do on the robot, before it runs: the sampled closed
// loop simulated in-process with the same core code the graph runs (the
// plant's PWM, encoders, noise and command delay; the wheel controller's
// estimator and control law), tick for tick as a lockstep run.
#pragma once

#include <cstdint>
#include <vector>

#include "ddsbot_core/diff_drive_plant.hpp"
#include "ddsbot_core/schedule.hpp"
#include "ddsbot_core/wheel_control_loop.hpp"
#include "ddsbot_recording_files/recording.hpp"

namespace ddsbot::sysid {

// The first setpoint step of the run, judged on the wheel's TRUE speed.
struct StepMetrics {
  bool found = false;       // false: the setpoint never changes
  double step_time_s{};     // when the setpoint changed
  double setpoint_rad_s{};  // to what
  double final_rad_s{};  // mean true speed over the step's last second (its last half if shorter)
  double steady_state_error_rad_s{};  // setpoint - final
  double rise_time_s{};               // 10 % to 90 % of the change to the final speed, interpolated
  double settling_time_s{};        // from the step until the speed stays within 5 % of the change
                                   // around the final speed (NaN: it never does)
  double overshoot_percent{};      // of the change, above the final speed
  double peak_voltage_v{};         // the largest |command| of the whole run
  bool saturates = false;          // a command reached the battery voltage
  double command_noise_rms_v{};    // standard deviation of the command over that last second
  double speed_noise_rms_rad_s{};  // and of the true speed
};

struct WheelPrediction {
  // Row k is tick k, t = k*period, k = 0 .. ticks of the duration, as the
  // plant's trace: the reference and the measured speed the controller used
  // for state k (measured NaN when it had none, at k = 0), the true speed at
  // t, the command answering state k (applied during the tick after t), and
  // the voltage that was applied during the tick ending at t.
  std::vector<double> t_s, setpoint_rad_s, velocity_rad_s, true_velocity_rad_s, command_v,
      applied_v;
  std::vector<std::int64_t> counts;
  StepMetrics metrics;
};

struct Prediction {
  core::PerWheel<WheelPrediction> wheels;
};

// robot_model is what the controllers are configured with (feedforward uses
// its motors); the plant has robot_model's constants with true_motors (which
// replace simulation.true_motors). Voltage segments drive the motors open loop.
// `automatic` estimators are resolved as in simulated mode (the difference
// quotient), and the controllers wait for their reference as in lockstep.
Prediction predict_closed_loop(const core::RobotParams& robot_model,
                               const core::PerWheel<core::MotorParams>& true_motors,
                               const core::ControllerSettings& settings,
                               const core::SimulationParams& simulation,
                               const std::vector<core::Segment>& segments, double duration_s);

// The metrics of one wheel's rows (battery_v for `saturates`).
StepMetrics step_metrics(const WheelPrediction& wheel, double battery_v);

// The prediction as a recording: t_s and per wheel setpoint_rad_s,
// velocity_rad_s (measured), predicted_velocity_rad_s (true), command_v,
// voltage_v (applied during the tick ending at t) and counts.
recording::Recording prediction_table(const Prediction& prediction);

// Course §3.5's closed-loop step: 0 rad/s for 1 s, then 1 rad/s to t = 4 s.
std::vector<core::Segment> seed_step_segments();
inline constexpr double kCourseStepDuration_s = 4.0;

}  // namespace ddsbot::sysid
