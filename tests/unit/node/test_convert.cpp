// The IDL boundary: every field lands where its name says, with its stamp.
#include <gtest/gtest.h>

#include "ddsbot_node/convert.hpp"
#include "ddsbot_dds/reader.hpp"
#include "msg/WheelPubSubTypes.h"

namespace {

using namespace ddsbot;

TEST(Convert, WheelReadingBecomesAStateWithItsTickAndStamp) {
  core::WheelReading reading;
  reading.counts = -1234;
  reading.position_rad = -2.4229;
  reading.velocity_rad_s = 0.19635;
  reading.applied_voltage_v = -3.0588;
  const msg::WheelState state = convert::to_msg(reading, 42, 420'000'000);
  EXPECT_EQ(state.header().seq(), 42u);
  EXPECT_EQ(state.header().stamp_ns(), 420'000'000);
  EXPECT_EQ(state.counts(), -1234);
  EXPECT_EQ(state.position_rad(), -2.4229);
  EXPECT_EQ(state.velocity_rad_s(), 0.19635);
  EXPECT_EQ(state.applied_voltage_v(), -3.0588);
  const core::WheelStateSample sample = convert::to_core(state);
  EXPECT_EQ(sample.seq, 42u);
  EXPECT_EQ(sample.stamp_ns, 420'000'000);
  EXPECT_EQ(sample.position_rad, -2.4229);
}

TEST(Convert, CommandNamesTheStateItAnswers) {
  core::VoltageCommand command;
  command.state_seq = 17;
  command.stamp_ns = 170'000'000;
  command.voltage_v = 1.5;
  const msg::WheelCommand out = convert::to_msg(command, 3);
  EXPECT_EQ(out.header().seq(), 3u);  // the command's own sequence
  EXPECT_EQ(out.header().stamp_ns(), 170'000'000);
  EXPECT_EQ(out.state_seq(), 17u);
  EXPECT_EQ(out.voltage_v(), 1.5);
}

TEST(Convert, BodyTwistSetpointAndPoseRoundTrip) {
  const msg::BodyCommand body = convert::to_msg(core::BodyTwist{0.03, -0.3}, 5, 50);
  EXPECT_EQ(body.header().seq(), 5u);
  const core::BodyTwist twist = convert::to_core(body);
  EXPECT_EQ(twist.linear_m_s, 0.03);
  EXPECT_EQ(twist.angular_rad_s, -0.3);

  const msg::WheelSetpoint setpoint = convert::setpoint_msg(1.25, 6, 60);
  EXPECT_EQ(setpoint.velocity_rad_s(), 1.25);
  EXPECT_EQ(setpoint.header().stamp_ns(), 60);

  const msg::Pose2D pose = convert::to_msg(core::Pose2D{1.0, -2.0, 3.0}, 0.1, 0.2, 7, 70);
  EXPECT_EQ(pose.linear_m_s(), 0.1);
  EXPECT_EQ(pose.angular_rad_s(), 0.2);
  const core::Pose2D back = convert::to_core(pose);
  EXPECT_EQ(back.x_m, 1.0);
  EXPECT_EQ(back.y_m, -2.0);
  EXPECT_EQ(back.phi_rad, 3.0);
}

TEST(Convert, OdometryEstimateCarriesTheCountsItCameFrom) {
  core::RobotParams robot;
  robot.wheel_radius_m = 0.035;
  robot.wheel_base_m = 0.20;
  robot.counts_per_rev = 3200;
  core::Odometry odometry(robot, core::IntegrationMethod::exact);
  odometry.update(10, 20, 0.01);
  odometry.update(110, 120, 0.01);  // 100 counts straight: 6.8722339e-3 m
  const msg::OdometryEstimate out = convert::to_msg(odometry, 9, 90);
  EXPECT_EQ(out.header().seq(), 9u);
  EXPECT_EQ(out.left_counts(), 110);
  EXPECT_EQ(out.right_counts(), 120);
  EXPECT_NEAR(out.x_m(), 6.8722339297e-3, 1e-12);
  EXPECT_EQ(convert::to_core(out).x_m, out.x_m());
}

TEST(DdsReader, ADefaultOneHasNothingToTake) {
  // A Reader that no Participant made (a PerWheel slot not filled yet).
  ddsbot::dds::Reader<msg::WheelStatePubSubType> reader;
  msg::WheelState state;
  EXPECT_FALSE(reader.take(state));
}

}  // namespace
