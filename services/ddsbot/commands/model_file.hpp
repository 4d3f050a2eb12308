// The motor constants a design starts from: identified.yaml (what `ddsbot
// sysid` writes), a robot constants file such as config/robot.yaml, or a
// graph config whose `robot:` names or holds one (all have a `motors:`
// block); or a recording.mcap of an open-loop step, identified as sysid does.
#pragma once

#include <string>

#include "ddsbot_core/motor_model.hpp"
#include "ddsbot_core/side.hpp"

namespace ddsbot::launcher {

// Throws std::runtime_error naming the file and what is missing or wrong.
core::PerWheel<core::MotorParams> read_motors(const std::string& path);

}  // namespace ddsbot::launcher
