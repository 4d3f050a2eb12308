// The one place where generated IDL types and core types meet.
#pragma once

#include <cstdint>

#include "ddsbot_core/diff_drive_plant.hpp"
#include "ddsbot_core/kinematics.hpp"
#include "ddsbot_core/odometry.hpp"
#include "ddsbot_core/pose.hpp"
#include "ddsbot_core/wheel_control_loop.hpp"
#include "msg/Body.h"
#include "msg/Wheel.h"

namespace ddsbot::convert {

void set_header(msg::SampleHeader& header, std::uint64_t seq, std::int64_t stamp_ns);

msg::WheelState to_msg(const core::WheelReading& reading, std::uint64_t seq, std::int64_t stamp_ns);
core::WheelStateSample to_core(const msg::WheelState& state);

msg::WheelCommand to_msg(const core::VoltageCommand& command, std::uint64_t seq);

core::BodyTwist to_core(const msg::BodyCommand& command);
msg::BodyCommand to_msg(const core::BodyTwist& twist, std::uint64_t seq, std::int64_t stamp_ns);

msg::WheelSetpoint setpoint_msg(double velocity_rad_s, std::uint64_t seq, std::int64_t stamp_ns);
msg::WheelSetpoint voltage_setpoint_msg(double voltage_v, std::uint64_t seq, std::int64_t stamp_ns);

msg::Pose2D to_msg(const core::Pose2D& pose, double linear_m_s, double angular_rad_s,
                   std::uint64_t seq, std::int64_t stamp_ns);
core::Pose2D to_core(const msg::Pose2D& pose);

msg::OdometryEstimate to_msg(const core::Odometry& odometry, std::uint64_t seq,
                             std::int64_t stamp_ns);
core::Pose2D to_core(const msg::OdometryEstimate& estimate);

}  // namespace ddsbot::convert
