// One wheel's open-loop record, as system identification reads it.
#pragma once

#include <cstddef>
#include <vector>

#include "ddsbot_core/side.hpp"
#include "ddsbot_recording_files/recording.hpp"

namespace ddsbot::sysid {

// Per sample i: the voltage applied during the tick that ENDS at t_s[i]
// (piecewise constant, already PWM-quantized), the wheel position at t_s[i]
// from the encoder counts, and the difference quotient of position over that
// tick (velocity_rad_s[0] has no previous sample and is 0).
struct WheelSeries {
  std::vector<double> t_s, voltage_v, position_rad, velocity_rad_s;
  std::size_t skipped_rows = 0;   // rows with a NaN in a column used (a lost state)
  std::vector<std::size_t> rows;  // the recording's row of each sample
  std::size_t setpoint_rows = 0;  // rows that follow a speed setpoint: a closed loop
};

// Values no recording of this robot can hold: a unit slip (mV for V, a
// scale factor) or a broken file. Far outside what the motors do (7.8 V,
// some 20 rad/s), and outside what the config accepts anywhere.
inline constexpr double kMaxAbsVoltage_v = 1000.0;
inline constexpr double kMaxAbsVelocity_rad_s = 1e5;
inline constexpr double kMaxAbsPosition_rad = 1e9;
inline constexpr double kMaxAbsTime_s = 1e8;

// The wheel's columns of a recording (see recording/columns.hpp). Without a
// position column (a MATLAB `data` matrix has only t, V, omega) the position
// is rebuilt as the running sum of omega*dt: the exact inverse of a
// difference quotient, so nothing is lost. A row with NaN in any column used
// (the recorder's mark for a state that was lost) is skipped and counted,
// whichever column it is in: the position and the piecewise-constant voltage
// around it still tell the motion. A recording whose voltage is applied from
// each sample on (recording::VoltageApplied::from_sample, the course's Arduino
// loop) is turned into this form: row i's tick ends at t[i] and had the
// voltage set at t[i-1]. Throws std::runtime_error naming what is missing,
// and the row of an infinite or absurd value (beyond the kMax* above).
WheelSeries wheel_series(const recording::Recording& recording, core::Side side);

// Whether the recording has that wheel's voltage column (sysid tries a wheel only then).
bool has_wheel(const recording::Recording& recording, core::Side side);

}  // namespace ddsbot::sysid
