// The serial gateway's node on a fake link, driven without DDS: the
// firmware's samples become wheel states (counts, position, speed over the
// sample's time, the PWM's voltage), and both wheels' commands one command
// frame of duties.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "ddsbot_node/topics.hpp"
#include "gateway_node.hpp"
#include "node_test.hpp"
#include "seed_robot.hpp"

namespace ddsbot::testing {
namespace {

using core::Side;

// A link that is up, whose samples the test queues and whose commands it reads.
class FakeLink final : public gateway::LinkPort {
 public:
  std::vector<protocol::Telemetry> samples;
  std::vector<protocol::Command> sent;
  bool reset = false;
  std::vector<protocol::Telemetry> take_samples(bool& board_reset) override {
    board_reset = reset;
    reset = false;
    std::vector<protocol::Telemetry> out;
    out.swap(samples);
    return out;
  }
  bool send(const protocol::Command& command) override {
    sent.push_back(command);
    return true;
  }
  gateway::LinkStatus status() const override {
    gateway::LinkStatus status;
    status.state = gateway::LinkState::linked;
    status.ever_linked = true;
    return status;
  }
};

protocol::Telemetry sample(std::uint32_t seq, std::uint32_t time_us, std::int32_t left,
                           std::int32_t right, std::int16_t left_pwm, std::int16_t right_pwm) {
  protocol::Telemetry t{};
  t.seq = seq;
  t.time_us = time_us;
  t.counts[0] = left;
  t.counts[1] = right;
  t.pwm[0] = left_pwm;
  t.pwm[1] = right_pwm;
  t.last_edge_us[0] = t.last_edge_us[1] = time_us;
  t.command_delay_us = 0xFFFFFFFFu;
  return t;
}

gateway::GatewayParams params() {
  gateway::GatewayParams p;
  p.robot = seed_robot();
  p.hardware.port = "/dev/fake";
  p.hardware.baud = 115200;
  p.gateway.command_timeout_s = 0.008;
  p.gateway.max_outage_s = 10.0;
  return p;
}

TEST(GatewayNode, PublishesTheFirmwaresSamplesAsWheelStates) {
  TestBus bus;
  NodeIo io = test_io(bus, "gateway");
  auto link = std::make_unique<FakeLink>();
  FakeLink& fake = *link;
  gateway::GatewayNode node(params(), io, std::move(link));
  ASSERT_TRUE(node.ready());
  fake.reset = true;  // the first session
  fake.samples = {sample(0, 0, 0, 0, 0, 0), sample(1, 10000, 100, -50, 98, -98)};
  node.react(at(0));
  const auto left = bus.written<msg::WheelState>(topics::wheel_state(Side::left));
  const auto right = bus.written<msg::WheelState>(topics::wheel_state(Side::right));
  ASSERT_EQ(left.size(), 2u);
  ASSERT_EQ(right.size(), 2u);
  // Firmware seq 1 at 10 000 us: the run's seq 1, stamp 10 ms.
  EXPECT_EQ(left[1].header().seq(), 1u);
  EXPECT_EQ(left[1].header().stamp_ns(), 10 * kMs);
  // 100 counts: 100 * 2*pi/3200 = 0.19635 rad, over 10 ms 19.635 rad/s.
  EXPECT_EQ(left[1].counts(), 100);
  EXPECT_NEAR(left[1].position_rad(), 100.0 * kTwoPi / 3200.0, 1e-15);
  EXPECT_NEAR(left[1].velocity_rad_s(), 100.0 * kTwoPi / 3200.0 / 0.01, 1e-12);
  EXPECT_NEAR(right[1].velocity_rad_s(), -50.0 * kTwoPi / 3200.0 / 0.01, 1e-12);
  // Duty 98 of 255 on a 7.8 V battery: 2.9976471 V, signed.
  EXPECT_NEAR(left[1].applied_voltage_v(), 98.0 / 255.0 * 7.8, 1e-12);
  EXPECT_NEAR(right[1].applied_voltage_v(), -98.0 / 255.0 * 7.8, 1e-12);
  // The first sample has no previous counts: speed 0.
  EXPECT_EQ(left[0].velocity_rad_s(), 0.0);

  // Both wheels answer tick 1: one command frame, the duties of their volts
  // (3 V: round(3/7.8*255) = 98; -1.5 V: round(-1.5/7.8*255) = -49).
  bus.feed(topics::wheel_command(Side::left), wheel_command(1, 10 * kMs, 3.0));
  bus.feed(topics::wheel_command(Side::right), wheel_command(1, 10 * kMs, -1.5));
  node.react(at(1 * kMs));
  ASSERT_FALSE(fake.sent.empty());
  const protocol::Command& command = fake.sent.back();
  EXPECT_EQ(command.answers, 1u);
  EXPECT_EQ(command.pwm[0], 98);
  EXPECT_EQ(command.pwm[1], -49);
}

TEST(GatewayNode, ABoardResetGoesOnWithTheRunsNumbers) {
  TestBus bus;
  NodeIo io = test_io(bus, "gateway");
  auto link = std::make_unique<FakeLink>();
  FakeLink& fake = *link;
  gateway::GatewayNode node(params(), io, std::move(link));
  fake.reset = true;
  fake.samples = {sample(0, 0, 0, 0, 0, 0), sample(1, 10000, 7, 7, 0, 0)};
  node.react(at(0));
  // The board restarts: its seq and clock start from 0 again, and so do
  // its counts. The run goes on one period after the last (seq 2, 20 ms),
  // and the first sample of the new boot has no speed.
  fake.reset = true;
  fake.samples = {sample(0, 0, 0, 0, 0, 0), sample(1, 10000, 4, 4, 0, 0)};
  node.react(at(1 * kMs));
  const auto left = bus.written<msg::WheelState>(topics::wheel_state(Side::left));
  ASSERT_EQ(left.size(), 4u);
  EXPECT_EQ(left[2].header().seq(), 2u);
  EXPECT_EQ(left[2].header().stamp_ns(), 20 * kMs);
  EXPECT_EQ(left[2].velocity_rad_s(), 0.0);
  EXPECT_EQ(left[3].header().seq(), 3u);
  EXPECT_NEAR(left[3].velocity_rad_s(), 4.0 * kTwoPi / 3200.0 / 0.01, 1e-12);
}

}  // namespace
}  // namespace ddsbot::testing
