#include "ddsbot_node/convert.hpp"

namespace ddsbot::convert {

void set_header(msg::SampleHeader& header, std::uint64_t seq, std::int64_t stamp_ns) {
  header.seq(seq);
  header.stamp_ns(stamp_ns);
}

msg::WheelState to_msg(const core::WheelReading& reading, std::uint64_t seq,
                       std::int64_t stamp_ns) {
  msg::WheelState state;
  set_header(state.header(), seq, stamp_ns);
  state.counts(reading.counts);
  state.position_rad(reading.position_rad);
  state.velocity_rad_s(reading.velocity_rad_s);
  state.applied_voltage_v(reading.applied_voltage_v);
  state.last_edge_stamp_ns(reading.last_edge_stamp_ns);
  state.last_edge_counts(reading.last_edge_counts);
  state.edges(reading.edges);
  return state;
}

core::WheelStateSample to_core(const msg::WheelState& state) {
  return core::WheelStateSample{
      state.header().seq(),       state.header().stamp_ns(), state.position_rad(), state.counts(),
      state.last_edge_stamp_ns(), state.last_edge_counts(),  state.edges()};
}

msg::WheelCommand to_msg(const core::VoltageCommand& command, std::uint64_t seq) {
  msg::WheelCommand out;
  set_header(out.header(), seq, command.stamp_ns);
  out.state_seq(command.state_seq);
  out.voltage_v(command.voltage_v);
  return out;
}

core::BodyTwist to_core(const msg::BodyCommand& command) {
  return core::BodyTwist{command.linear_m_s(), command.angular_rad_s()};
}

msg::BodyCommand to_msg(const core::BodyTwist& twist, std::uint64_t seq, std::int64_t stamp_ns) {
  msg::BodyCommand out;
  set_header(out.header(), seq, stamp_ns);
  out.linear_m_s(twist.linear_m_s);
  out.angular_rad_s(twist.angular_rad_s);
  return out;
}

msg::WheelSetpoint setpoint_msg(double velocity_rad_s, std::uint64_t seq, std::int64_t stamp_ns) {
  msg::WheelSetpoint out;
  set_header(out.header(), seq, stamp_ns);
  out.velocity_rad_s(velocity_rad_s);
  return out;
}

msg::WheelSetpoint voltage_setpoint_msg(double voltage_v, std::uint64_t seq,
                                        std::int64_t stamp_ns) {
  msg::WheelSetpoint out;
  set_header(out.header(), seq, stamp_ns);
  out.open_loop(true);
  out.voltage_v(voltage_v);
  return out;
}

core::Pose2D to_core(const msg::Pose2D& pose) {
  return core::Pose2D{pose.x_m(), pose.y_m(), pose.phi_rad()};
}

msg::Pose2D to_msg(const core::Pose2D& pose, double linear_m_s, double angular_rad_s,
                   std::uint64_t seq, std::int64_t stamp_ns) {
  msg::Pose2D out;
  set_header(out.header(), seq, stamp_ns);
  out.x_m(pose.x_m);
  out.y_m(pose.y_m);
  out.phi_rad(pose.phi_rad);
  out.linear_m_s(linear_m_s);
  out.angular_rad_s(angular_rad_s);
  return out;
}

msg::OdometryEstimate to_msg(const core::Odometry& odometry, std::uint64_t seq,
                             std::int64_t stamp_ns) {
  msg::OdometryEstimate out;
  set_header(out.header(), seq, stamp_ns);
  out.x_m(odometry.pose().x_m);
  out.y_m(odometry.pose().y_m);
  out.phi_rad(odometry.pose().phi_rad);
  out.linear_m_s(odometry.linear_m_s());
  out.angular_rad_s(odometry.angular_rad_s());
  out.left_counts(odometry.left_counts());
  out.right_counts(odometry.right_counts());
  return out;
}

core::Pose2D to_core(const msg::OdometryEstimate& estimate) {
  return core::Pose2D{estimate.x_m(), estimate.y_m(), estimate.phi_rad()};
}

}  // namespace ddsbot::convert
