// One wheel's open-loop record, as system identification reads it.
#pragma once

#include <cstddef>
#include <vector>

#include "ddsbot_core/side.hpp"
#include "ddsbot_recording/recording.hpp"

namespace ddsbot::sysid {

// Per sample i: the voltage applied during the tick that ENDS at t_s[i]
// (piecewise constant, already PWM-quantized), the wheel position at t_s[i]
// from the encoder counts, and the difference quotient of position over that
// tick (velocity_rad_s[0] has no previous sample and is 0).
struct WheelSeries {
  std::vector<double> t_s, voltage_v, position_rad, velocity_rad_s;
  std::size_t skipped_rows = 0;   // rows without this wheel's sample (NaN: a lost state)
  std::vector<std::size_t> rows;  // the recording's row of each sample
};

// The wheel's columns of a recording (see recording/columns.hpp). Without a
// position column (a MATLAB `data` matrix has only t, V, omega) the position
// is rebuilt as the running sum of omega*dt: the exact inverse of a
// difference quotient, so nothing is lost. A row with NaN in a needed column
// (the recorder's mark for a state that was lost) is skipped: the position
// and the piecewise-constant voltage around it still tell the motion.
// Throws std::runtime_error naming what is missing.
WheelSeries wheel_series(const recording::Recording& recording, core::Side side);

// Whether the recording has that wheel's voltage column (sysid tries a wheel only then).
bool has_wheel(const recording::Recording& recording, core::Side side);

}  // namespace ddsbot::sysid
