// The IDL boundary: every field lands where its name says, with its stamp.
#include <gtest/gtest.h>

#include "ddsbot_common/convert.hpp"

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

}  // namespace
