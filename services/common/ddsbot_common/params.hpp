// The one place where validated config becomes core parameters.
#pragma once

#include <vector>

#include "config/config.hpp"
#include "ddsbot_core/diff_drive_plant.hpp"
#include "ddsbot_core/kinematics.hpp"
#include "ddsbot_core/odometry.hpp"
#include "ddsbot_core/schedule.hpp"
#include "ddsbot_core/wheel_control_loop.hpp"

namespace ddsbot::params {

core::MotorParams motor(const config::RobotConfig& robot, core::Side side);
core::PlantParams plant(const config::Config& config);
core::DiffDriveKinematics kinematics(const config::RobotConfig& robot);
core::WheelControlLoopParams wheel_loop(const config::Config& config, core::Side side);
core::OdometryParams odometry(const config::Config& config);
std::vector<core::Segment> segments(const config::ScenarioConfig& scenario);

// K*Kp/(1 + K*Kp): the P loop's steady-state fraction of the setpoint.
double p_steady_state_fraction(const config::Config& config, core::Side side);

}  // namespace ddsbot::params
