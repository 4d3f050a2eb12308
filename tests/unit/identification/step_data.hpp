// Open-loop step records made in-process by the core's simulated robot, as
// the recorder would write them: the course §3.3 experiment (0 V, a step from
// 1 s to 3 s, 0 V to 4 s) through 8-bit PWM, 3200-count encoders and the
// course's noise.
#pragma once

#include <cstdint>

#include "ddsbot_core/diff_drive_plant.hpp"
#include "ddsbot_core/side.hpp"
#include "ddsbot_recording_files/recording.hpp"

namespace ddsbot::testing {

struct StepRun {
  core::PerWheel<core::MotorParams> motors{{core::MotorParams{2.2, 5.0}, {2.2, 5.0}}};
  double step_v = 3.0;
  double on_s = 1.0;
  double off_s = 3.0;
  double duration_s = 4.0;
  bool noise = true;  // power 1e-4 at 0.01 s: 0.1 rad/s on the measured speed
  std::uint64_t seed = 1;
  double command_delay_s = 0.0;
  double battery_v = 7.8;
};

// One row per tick, t = 0 .. duration: t_s and per wheel voltage_v (applied
// during the tick ending at t), position_rad, velocity_rad_s and counts.
recording::Recording record_step(const StepRun& run);

}  // namespace ddsbot::testing
