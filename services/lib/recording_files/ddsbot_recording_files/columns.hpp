// The recording's column names, written once for the recorder, sysid and plot.
#pragma once

#include <string>

#include "ddsbot_core/side.hpp"

namespace ddsbot::recording::column {

inline constexpr const char* kTime = "t_s";  // the run's time: seq k at k sample periods
inline constexpr const char* kSeq = "seq";   // the wheel-state tick

// Per wheel: "<left|right>_<what>".
inline std::string wheel(core::Side side, const char* what) {
  return std::string(side == core::Side::left ? "left_" : "right_") + what;
}
inline constexpr const char* kVoltage = "voltage_v";        // applied during the tick ending at t
inline constexpr const char* kVelocity = "velocity_rad_s";  // measured (difference quotient)
inline constexpr const char* kPosition = "position_rad";    // from the encoder counts
inline constexpr const char* kCounts = "counts";
inline constexpr const char* kCommand = "command_v";        // the command answering this state
inline constexpr const char* kSetpoint = "setpoint_rad_s";  // the reference in force at t
inline constexpr const char* kModelVelocity =
    "model_velocity_rad_s";  // added by plot: open-loop model
inline constexpr const char* kPredictedVelocity = "predicted_velocity_rad_s";  // closed-loop model

inline constexpr const char* kOdomX = "odom_x_m";
inline constexpr const char* kOdomY = "odom_y_m";
inline constexpr const char* kOdomPhi = "odom_phi_rad";
inline constexpr const char* kTruthX = "truth_x_m";  // NaN without ground truth
inline constexpr const char* kTruthY = "truth_y_m";
inline constexpr const char* kTruthPhi = "truth_phi_rad";
// Added by `plot --compare OTHER`: OTHER's odometry at the same seq.
inline constexpr const char* kComparedX = "compared_odom_x_m";
inline constexpr const char* kComparedY = "compared_odom_y_m";
inline constexpr const char* kComparedPhi = "compared_odom_phi_rad";

}  // namespace ddsbot::recording::column
