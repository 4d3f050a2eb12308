// ddsbot-ros2's node and conversions, with a fake ROS 2 side: names under
// the namespace and prefix, the odometry as nav_msgs/Odometry worked by
// hand, joint states paired by tick, cmd_vel to the body command at the
// newest stamp, and a garbled cmd_vel stopping the robot.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ddsbot_config/tables.hpp"
#include "ddsbot_node/topics.hpp"
#include "node_test.hpp"
#include "ros2_node.hpp"
#include "seed_robot.hpp"

namespace ddsbot::testing {
namespace {

using core::Side;
namespace r2 = ddsbot::ros2;

class FakeRos2 final : public r2::Ros2Link {
 public:
  struct Record {
    std::vector<r2::Odometry> odometry;
    std::vector<r2::TfMessage> tf, tf_static;
    std::vector<r2::JointState> joints;
    std::vector<r2::DiagnosticArray> diagnostics;
    std::vector<r2::Twist> cmd_vel;  // to hand out
  };
  explicit FakeRos2(Record& record) : record_(record) {}
  void write_odometry(r2::Odometry& m) override { record_.odometry.push_back(m); }
  void write_tf(r2::TfMessage& m) override { record_.tf.push_back(m); }
  void write_tf_static(r2::TfMessage& m) override { record_.tf_static.push_back(m); }
  void write_joint_state(r2::JointState& m) override { record_.joints.push_back(m); }
  void write_diagnostics(r2::DiagnosticArray& m) override { record_.diagnostics.push_back(m); }
  std::vector<r2::Twist> take_cmd_vel() override {
    std::vector<r2::Twist> out;
    out.swap(record_.cmd_vel);
    return out;
  }

 private:
  Record& record_;
};

config::Ros2Section ros2_defaults() { return config::ros2_table().defaults(); }

r2::Twist twist(double vx, double wz, double vy = 0.0) {
  r2::Twist t;
  t.linear().x(vx);
  t.linear().y(vy);
  t.angular().z(wz);
  return t;
}

struct Fixture {
  TestBus bus;
  NodeIo io = test_io(bus, "ros2");
  FakeRos2::Record record;
  r2::Ros2Node node{r2::Ros2NodeParams{seed_robot(), "robot_a", ros2_defaults(), false}, io,
                    std::make_unique<FakeRos2>(record)};
};

TEST(Ros2Names, TheNamespaceAndPrefixTakeTheRobotsName) {
  const r2::Names names(ros2_defaults(), "robot_a");
  EXPECT_EQ(names.ros_namespace(), "/robot_a");
  EXPECT_EQ(names.dds_topic("odom"), "rt/robot_a/odom");
  EXPECT_EQ(names.frames().odom, "robot_a/odom");
  EXPECT_EQ(names.frames().base, "robot_a/base_link");
  EXPECT_EQ(names.frames().left_wheel, "robot_a/left_wheel");
  config::Ros2Section root = ros2_defaults();
  root.ros_namespace = "/";
  root.frame_prefix = "";
  const r2::Names plain(root, "robot_a");
  EXPECT_EQ(plain.dds_topic("cmd_vel"), "rt/cmd_vel");
  EXPECT_EQ(plain.frames().odom, "odom");
  root.ros_namespace = "/fleet/{robot}";
  EXPECT_EQ(r2::Names(root, "b").dds_topic("tf"), "rt/fleet/b/tf");
}

TEST(Ros2Messages, RosTimeKeepsNanosecPositiveBeforeZero) {
  EXPECT_EQ(r2::ros_time(1'500'000'000).sec(), 1);
  EXPECT_EQ(r2::ros_time(1'500'000'000).nanosec(), 500'000'000u);
  // -1.7 s is sec -2, nanosec 3e8 (builtin_interfaces/Time's own example).
  EXPECT_EQ(r2::ros_time(-1'700'000'000).sec(), -2);
  EXPECT_EQ(r2::ros_time(-1'700'000'000).nanosec(), 300'000'000u);
}

TEST(Ros2Messages, AGarbledOrSidewaysTwistIsToldApart) {
  EXPECT_FALSE(r2::from_twist(twist(std::numeric_limits<double>::quiet_NaN(), 0)).has_value());
  EXPECT_FALSE(r2::from_twist(twist(0, 0, std::numeric_limits<double>::infinity())).has_value());
  const auto sideways = r2::from_twist(twist(0.1, 0.2, 0.3));
  ASSERT_TRUE(sideways.has_value());
  EXPECT_TRUE(sideways->other_axes);
  EXPECT_EQ(sideways->twist.linear_m_s, 0.1);
  EXPECT_EQ(sideways->twist.angular_rad_s, 0.2);
}

TEST(Ros2Node, TheOdometryGoesOutAsNavMsgsOdometryAndTf) {
  Fixture f;
  f.node.start(at(0));
  // tf_static: each wheel's axle b/2 = 0.1 m to its side, r = 0.035 m up.
  ASSERT_EQ(f.record.tf_static.size(), 1u);
  const auto& mounts = f.record.tf_static[0].transforms();
  ASSERT_EQ(mounts.size(), 2u);
  EXPECT_EQ(mounts[0].header().frame_id(), "robot_a/base_link");
  EXPECT_EQ(mounts[0].child_frame_id(), "robot_a/left_wheel");
  EXPECT_DOUBLE_EQ(mounts[0].transform().translation().y(), 0.1);
  EXPECT_DOUBLE_EQ(mounts[1].transform().translation().y(), -0.1);
  EXPECT_DOUBLE_EQ(mounts[1].transform().translation().z(), 0.035);

  msg::OdometryEstimate estimate;
  estimate.header().seq(7);
  estimate.header().stamp_ns(2'070'000'000);
  estimate.x_m(0.3);
  estimate.y_m(0.4);
  estimate.phi_rad(M_PI / 3.0);
  estimate.linear_m_s(0.05);
  estimate.angular_rad_s(-0.2);
  f.bus.feed(topics::kOdometry, estimate);
  f.node.react(at(0));
  ASSERT_EQ(f.record.odometry.size(), 1u);
  const r2::Odometry& o = f.record.odometry[0];
  EXPECT_EQ(o.header().stamp().sec(), 2);
  EXPECT_EQ(o.header().stamp().nanosec(), 70'000'000u);
  EXPECT_EQ(o.header().frame_id(), "robot_a/odom");
  EXPECT_EQ(o.child_frame_id(), "robot_a/base_link");
  EXPECT_EQ(o.pose().pose().position().x(), 0.3);
  EXPECT_EQ(o.pose().pose().position().y(), 0.4);
  // Yaw 60 degrees: q = (0, 0, sin 30 deg, cos 30 deg) = (0, 0, 0.5, 0.8660254).
  EXPECT_NEAR(o.pose().pose().orientation().z(), 0.5, 1e-15);
  EXPECT_NEAR(o.pose().pose().orientation().w(), 0.8660254037844386, 1e-15);
  EXPECT_EQ(o.twist().twist().linear().x(), 0.05);
  EXPECT_EQ(o.twist().twist().angular().z(), -0.2);
  // The covariance model's, at (0.3, 0.4): its own test works the numbers.
  const core::OdometryCovariance model(seed_robot(), seed_robot().sample_period_s);
  EXPECT_EQ(o.pose().covariance(), model.pose(0.3, 0.4));
  EXPECT_EQ(o.twist().covariance(), model.twist());
  ASSERT_EQ(f.record.tf.size(), 1u);
  const auto& t = f.record.tf[0].transforms().at(0);
  EXPECT_EQ(t.child_frame_id(), "robot_a/base_link");
  EXPECT_EQ(t.transform().translation().y(), 0.4);
  EXPECT_NEAR(t.transform().rotation().z(), 0.5, 1e-15);
}

TEST(Ros2Node, JointStatesPairBothWheelsOfOneTick) {
  Fixture f;
  f.bus.feed(topics::wheel_state(Side::left), wheel_state(3, 30 * kMs, 800));
  f.node.react(at(0));
  EXPECT_TRUE(f.record.joints.empty());  // the right wheel of tick 3 is not in yet
  msg::WheelState right = wheel_state(3, 30 * kMs, -1600);
  right.velocity_rad_s(-2.5);
  f.bus.feed(topics::wheel_state(Side::right), right);
  f.node.react(at(0));
  ASSERT_EQ(f.record.joints.size(), 1u);
  const r2::JointState& j = f.record.joints[0];
  EXPECT_EQ(j.name(), (std::vector<std::string>{"left_wheel_joint", "right_wheel_joint"}));
  // 800 counts = a quarter turn = pi/2; -1600 = -pi.
  EXPECT_NEAR(j.position()[0], M_PI / 2.0, 1e-15);
  EXPECT_NEAR(j.position()[1], -M_PI, 1e-15);
  EXPECT_EQ(j.velocity()[1], -2.5);
  EXPECT_TRUE(j.effort().empty());
  EXPECT_EQ(j.header().stamp().nanosec(), 30'000'000u);
}

TEST(Ros2Node, CmdVelBecomesTheBodyCommandAtTheNewestStamp) {
  Fixture f;
  f.bus.feed(topics::wheel_state(Side::left), wheel_state(5, 50 * kMs, 0));
  f.bus.feed(topics::wheel_state(Side::right), wheel_state(6, 60 * kMs, 0));
  f.record.cmd_vel = {twist(0.2, 0.5)};
  f.node.react(at(0));
  auto body = f.bus.written<msg::BodyCommand>(topics::kBodyCommand, true);
  ASSERT_EQ(body.size(), 1u);
  EXPECT_EQ(body[0].header().stamp_ns(), 60 * kMs);
  EXPECT_EQ(body[0].linear_m_s(), 0.2);
  EXPECT_EQ(body[0].angular_rad_s(), 0.5);
  // A garbled one: a stop, not the last command kept.
  f.record.cmd_vel = {twist(std::numeric_limits<double>::quiet_NaN(), 0.5)};
  f.node.react(at(0));
  body = f.bus.written<msg::BodyCommand>(topics::kBodyCommand, true);
  ASSERT_EQ(body.size(), 1u);
  EXPECT_EQ(body[0].linear_m_s(), 0.0);
  EXPECT_EQ(body[0].angular_rad_s(), 0.0);
  EXPECT_EQ(body[0].header().seq(), 1u);
  // Driven, then ended: a last zero command.
  f.node.shutdown();
  body = f.bus.written<msg::BodyCommand>(topics::kBodyCommand, true);
  ASSERT_EQ(body.size(), 1u);
  EXPECT_EQ(body[0].linear_m_s(), 0.0);
}

TEST(Ros2Node, DiagnosticsOncePerPeriodOfMessageTimeWithEachServicesState) {
  Fixture f;  // diagnostics_period_s: 1 s
  msg::ServiceStatus status;
  status.service("controller_left");
  status.state(msg::SERVICE_FAILED);
  status.detail("no wheel state");
  f.bus.feed(topics::kStatus, status);
  for (std::uint64_t tick = 1; tick <= 250; ++tick) {  // 10 ms .. 2.5 s
    f.bus.feed(topics::wheel_state(Side::left),
               wheel_state(tick, static_cast<std::int64_t>(tick) * 10 * kMs, 0));
    f.node.react(at(0));
  }
  // At 10 ms (the first state), 1.01 s and 2.01 s.
  ASSERT_EQ(f.record.diagnostics.size(), 3u);
  EXPECT_EQ(f.record.diagnostics[1].header().stamp().sec(), 1);
  EXPECT_EQ(f.record.diagnostics[1].header().stamp().nanosec(), 10'000'000u);
  const auto& s = f.record.diagnostics[0].status().at(0);
  EXPECT_EQ(s.level(), 2);  // ERROR
  EXPECT_EQ(s.name(), "robot_a: controller_left");
  EXPECT_EQ(s.message(), "failed");
  EXPECT_EQ(s.values().at(1).value(), "no wheel state");
}

// In hardware mode the serial link's health joins them: down is an ERROR.
TEST(Ros2Node, InHardwareModeTheLinksHealthIsADiagnostic) {
  TestBus bus;
  NodeIo io = test_io(bus, "ros2");
  FakeRos2::Record record;
  r2::Ros2Node node(r2::Ros2NodeParams{seed_robot(), "robot_a", ros2_defaults(), true}, io,
                    std::make_unique<FakeRos2>(record));
  msg::LinkHealth health;
  health.port("/dev/ttyACM0");
  health.linked(false);
  health.state("no telemetry for 0.2 s");
  health.frames_lost(12);
  bus.feed(topics::kLinkHealth, health);
  bus.feed(topics::wheel_state(Side::left), wheel_state(1, 10 * kMs, 0));
  node.react(at(0));
  ASSERT_EQ(record.diagnostics.size(), 1u);
  ASSERT_EQ(record.diagnostics[0].status().size(), 1u);
  const auto& link = record.diagnostics[0].status()[0];
  EXPECT_EQ(link.level(), 2);
  EXPECT_EQ(link.name(), "robot_a: serial link");
  EXPECT_EQ(link.message(), "no telemetry for 0.2 s");
  EXPECT_EQ(link.hardware_id(), "/dev/ttyACM0");
  EXPECT_EQ(link.values().at(1).key(), "frames_lost");
  EXPECT_EQ(link.values().at(1).value(), "12");
}

}  // namespace
}  // namespace ddsbot::testing
