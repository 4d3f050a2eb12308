#include "ros2_messages.hpp"

#include <cmath>

namespace ddsbot::ros2 {

namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;

geometry_msgs::msg::dds_::Quaternion_ yaw_quaternion(double phi_rad) {
  geometry_msgs::msg::dds_::Quaternion_ q;
  q.x(0.0);
  q.y(0.0);
  q.z(std::sin(phi_rad / 2.0));
  q.w(std::cos(phi_rad / 2.0));
  return q;
}

geometry_msgs::msg::dds_::Quaternion_ identity() { return yaw_quaternion(0.0); }

std_msgs::msg::dds_::Header_ header(std::int64_t stamp_ns, const std::string& frame_id) {
  std_msgs::msg::dds_::Header_ h;
  h.stamp(ros_time(stamp_ns));
  h.frame_id(frame_id);
  return h;
}

diagnostic_msgs::msg::dds_::KeyValue_ key_value(const std::string& key, const std::string& value) {
  diagnostic_msgs::msg::dds_::KeyValue_ kv;
  kv.key(key);
  kv.value(value);
  return kv;
}

const char* state_name(msg::ServiceState state) {
  switch (state) {
    case msg::SERVICE_STARTING: return "starting";
    case msg::SERVICE_READY: return "ready";
    case msg::SERVICE_RUNNING: return "running";
    case msg::SERVICE_FINISHED: return "finished";
    case msg::SERVICE_FAILED: return "failed";
    case msg::SERVICE_STOPPING: return "stopping";
  }
  return "?";
}

}  // namespace

RosTime ros_time(std::int64_t stamp_ns) {
  std::int64_t seconds = stamp_ns / kNsPerS;
  std::int64_t rest = stamp_ns % kNsPerS;
  if (rest < 0) {  // C++ truncates toward 0; ROS 2 wants nanosec >= 0
    rest += kNsPerS;
    seconds -= 1;
  }
  RosTime t;
  t.sec(static_cast<std::int32_t>(seconds));
  t.nanosec(static_cast<std::uint32_t>(rest));
  return t;
}

Odometry to_odometry(const msg::OdometryEstimate& estimate, const Frames& frames,
                     const core::OdometryCovariance& covariance) {
  Odometry odometry;
  odometry.header(header(estimate.header().stamp_ns(), frames.odom));
  odometry.child_frame_id(frames.base);
  auto& pose = odometry.pose();
  pose.pose().position().x(estimate.x_m());
  pose.pose().position().y(estimate.y_m());
  pose.pose().position().z(0.0);
  pose.pose().orientation(yaw_quaternion(estimate.phi_rad()));
  pose.covariance(covariance.pose(estimate.x_m(), estimate.y_m()));
  auto& twist = odometry.twist();
  twist.twist().linear().x(estimate.linear_m_s());
  twist.twist().angular().z(estimate.angular_rad_s());
  twist.covariance(covariance.twist());
  return odometry;
}

TfMessage odom_transform(const msg::OdometryEstimate& estimate, const Frames& frames) {
  geometry_msgs::msg::dds_::TransformStamped_ t;
  t.header(header(estimate.header().stamp_ns(), frames.odom));
  t.child_frame_id(frames.base);
  t.transform().translation().x(estimate.x_m());
  t.transform().translation().y(estimate.y_m());
  t.transform().rotation(yaw_quaternion(estimate.phi_rad()));
  TfMessage message;
  message.transforms().push_back(t);
  return message;
}

TfMessage wheel_mounts(const core::RobotParams& robot, const Frames& frames) {
  TfMessage message;
  for (const auto& [child, side_y] :
       {std::pair{frames.left_wheel, 1.0}, std::pair{frames.right_wheel, -1.0}}) {
    geometry_msgs::msg::dds_::TransformStamped_ t;
    t.header(header(0, frames.base));
    t.child_frame_id(child);
    t.transform().translation().y(side_y * robot.wheel_base_m / 2.0);
    t.transform().translation().z(robot.wheel_radius_m);
    t.transform().rotation(identity());
    message.transforms().push_back(t);
  }
  return message;
}

JointState joint_state(const msg::WheelState& left, const msg::WheelState& right,
                       const std::string& frame_id) {
  JointState state;
  state.header(header(left.header().stamp_ns(), frame_id));  // "" as robot_state_publisher expects
  state.name({kLeftWheelJoint, kRightWheelJoint});
  state.position({left.position_rad(), right.position_rad()});
  state.velocity({left.velocity_rad_s(), right.velocity_rad_s()});
  return state;
}

DiagnosticStatus service_diagnostic(const ServiceHealth& health, const std::string& robot_name) {
  DiagnosticStatus status;
  Level level = Level::ok;
  if (health.stale) {
    level = Level::stale;
  } else if (health.state == msg::SERVICE_FAILED) {
    level = Level::error;
  } else if (health.state == msg::SERVICE_STARTING || health.state == msg::SERVICE_STOPPING) {
    level = Level::warn;
  }
  status.level(static_cast<std::uint8_t>(level));
  status.name(robot_name + ": " + health.service);
  status.message(health.stale ? std::string("no heartbeat") : std::string(state_name(health.state)));
  status.hardware_id(robot_name);
  status.values({key_value("state", state_name(health.state)), key_value("detail", health.detail)});
  return status;
}

DiagnosticStatus link_diagnostic(const msg::LinkHealth& health, const std::string& robot_name) {
  DiagnosticStatus status;
  status.level(static_cast<std::uint8_t>(health.linked() ? Level::ok : Level::error));
  status.name(robot_name + ": serial link");
  status.message(health.state());
  status.hardware_id(health.port());
  const auto count = [](unsigned long long n) { return std::to_string(n); };
  status.values({
      key_value("frames_received", count(health.frames_received())),
      key_value("frames_lost", count(health.frames_lost())),
      key_value("crc_errors", count(health.crc_errors())),
      key_value("reconnects", count(health.reconnects())),
      key_value("outage_s", std::to_string(health.outage_s())),
      key_value("round_trip_p99_us", std::to_string(health.round_trip_p99_us())),
      key_value("driver_fault_samples", count(health.driver_fault_samples())),
  });
  return status;
}

std::optional<CmdVel> from_twist(const Twist& twist) {
  const double values[] = {twist.linear().x(),  twist.linear().y(),  twist.linear().z(),
                           twist.angular().x(), twist.angular().y(), twist.angular().z()};
  for (double v : values) {
    if (!std::isfinite(v)) return std::nullopt;
  }
  CmdVel cmd;
  cmd.twist.linear_m_s = twist.linear().x();
  cmd.twist.angular_rad_s = twist.angular().z();
  cmd.other_axes = values[1] != 0.0 || values[2] != 0.0 || values[3] != 0.0 || values[4] != 0.0;
  return cmd;
}

}  // namespace ddsbot::ros2
