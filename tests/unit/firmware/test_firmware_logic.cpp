// The firmware's decisions with simulated time: the command watchdog, the
// sample clock, and the firmware core's answers to the host.
#include <gtest/gtest.h>

#include <vector>

#include "ddsbot_firmware.h"

namespace {

using namespace ddsbot;
using firmware::CommandWatchdog;
using firmware::Firmware;
using firmware::SampleClock;
using firmware::WheelSnapshot;

TEST(CommandWatchdog, TripsAfterTheTimeoutAndTheNextCommandResumes) {
  CommandWatchdog w;
  w.set_timeout_ms(200);
  EXPECT_FALSE(w.check(0));  // never fed: nothing applies, but no trip either
  EXPECT_EQ(w.trips(), 0);
  w.feed(1000);
  EXPECT_TRUE(w.check(201000));  // exactly 200 ms: still fine
  EXPECT_FALSE(w.check(201001));
  EXPECT_TRUE(w.tripped());
  EXPECT_FALSE(w.check(500000));
  EXPECT_EQ(w.trips(), 1);  // one trip, however long it lasts
  w.feed(500000);
  EXPECT_TRUE(w.check(500001));
  EXPECT_EQ(w.trips(), 1);
}

TEST(CommandWatchdog, MicrosWrappingChangesNothing) {
  CommandWatchdog w;
  w.set_timeout_ms(200);
  w.feed(0xFFFFFF00u);            // 256 us before micros() wraps
  EXPECT_TRUE(w.check(150000));   // 150256 us later
  EXPECT_FALSE(w.check(200300));  // 200556 us later
}

TEST(SampleClock, AbsoluteDeadlinesAndSkippedPeriods) {
  SampleClock c;
  EXPECT_FALSE(c.due(0));  // not started
  c.start(1000, 10000);
  EXPECT_FALSE(c.due(10999));
  EXPECT_TRUE(c.due(11300));  // 300 us late
  EXPECT_EQ(c.deadline_us(), 11000u);
  EXPECT_FALSE(c.due(20999));
  EXPECT_TRUE(c.due(21000));  // the grid, not wake + period
  EXPECT_EQ(c.deadline_us(), 21000u);
  // 25 ms late for the 31 ms deadline: 41 and 51 are skipped, next is 61.
  EXPECT_TRUE(c.due(56000));
  EXPECT_EQ(c.deadline_us(), 31000u);
  EXPECT_EQ(c.skipped(), 2u);
  EXPECT_FALSE(c.due(60999));
  EXPECT_TRUE(c.due(61000));
}

// Drives a Firmware with host frames and collects what it sends.
struct Bench {
  Firmware fw;
  bool driver_fault = false;    // the shield's nSF, as the sketch reads it
  protocol::FrameDecoder host;  // what the host would decode

  void send(const uint8_t* wire, uint8_t size, uint32_t now_us) {
    for (uint8_t i = 0; i < size; ++i) fw.on_byte(wire[i], now_us);
  }
  template <typename Message>
  void send(uint8_t type, const Message& m, uint32_t now_us) {
    uint8_t wire[protocol::kMaxWire];
    send(wire, protocol::encode_frame(type, m, wire), now_us);
  }
  // The frame types in `bytes`.
  std::vector<uint8_t> types(const uint8_t* bytes, uint8_t size) {
    std::vector<uint8_t> out;
    for (uint8_t i = 0; i < size; ++i) {
      if (host.feed(bytes[i]) == protocol::Decoded::frame) out.push_back(host.type());
    }
    return out;
  }
  protocol::Telemetry sample(uint32_t now_us, const WheelSnapshot (&wheels)[2]) {
    uint8_t wire[protocol::kMaxWire];
    EXPECT_TRUE(fw.sample_due(now_us));
    const uint8_t size = fw.telemetry(wheels, driver_fault, now_us, wire);
    EXPECT_EQ(types(wire, size), std::vector<uint8_t>{protocol::kTelemetry});
    protocol::Telemetry t{};
    host.payload(t);
    return t;
  }
};

const WheelSnapshot kStill[2] = {{0, 0, 0, 0}, {0, 0, 0, 0}};

TEST(Firmware, SaysHelloEveryHalfSecondUntilSetUp) {
  Bench b;
  uint8_t wire[protocol::kMaxWire];
  EXPECT_EQ(b.types(wire, b.fw.hello(0, wire)), std::vector<uint8_t>{protocol::kHello});
  EXPECT_EQ(b.fw.hello(499999, wire), 0);
  EXPECT_GT(b.fw.hello(500000, wire), 0);
  EXPECT_FALSE(b.fw.sample_due(1000000));  // no sampling before the setup
  b.send(protocol::kSetup, protocol::Setup{10000, 200, 0, 0}, 1000000);
  EXPECT_EQ(b.types(wire, b.fw.take_reply(wire)), std::vector<uint8_t>{protocol::kSetupAck});
  protocol::SetupAck ack{};
  b.host.payload(ack);
  EXPECT_EQ(ack.accepted, 1);
  EXPECT_EQ(b.fw.hello(2000000, wire), 0);  // set up: no more hellos
  EXPECT_TRUE(b.fw.sample_due(1010000));
}

TEST(Firmware, RefusesASetupOutOfRange) {
  Bench b;
  uint8_t wire[protocol::kMaxWire];
  b.send(protocol::kSetup, protocol::Setup{500, 200, 0, 0}, 0);  // 0.5 ms: too fast
  b.types(wire, b.fw.take_reply(wire));
  protocol::SetupAck ack{};
  b.host.payload(ack);
  EXPECT_EQ(ack.accepted, 0);
  EXPECT_FALSE(b.fw.set_up());
  b.send(protocol::kSetup, protocol::Setup{10000, 200, 0, 2000000}, 0);  // 2 Mbaud
  b.types(wire, b.fw.take_reply(wire));
  b.host.payload(ack);
  EXPECT_EQ(ack.accepted, 0);
}

TEST(Firmware, AppliesCommandsUntilTheWatchdogTrips) {
  Bench b;
  b.send(protocol::kSetup, protocol::Setup{10000, 200, protocol::kInvertRightMotor, 115200}, 0);
  uint8_t wire[protocol::kMaxWire];
  b.fw.take_reply(wire);
  EXPECT_EQ(b.fw.take_baud(), 115200u);  // once the ack is out
  EXPECT_EQ(b.fw.take_baud(), 0u);
  EXPECT_TRUE(b.fw.motor_inverted(1));
  EXPECT_FALSE(b.fw.motor_inverted(0));

  const protocol::Telemetry first = b.sample(10000, kStill);
  EXPECT_EQ(first.seq, 0u);
  EXPECT_EQ(first.time_us, 0u);  // sample 0 is time 0 (micros() 10000)
  EXPECT_EQ(first.pwm[0], 0);    // nothing commanded yet
  // The command answering sample 0 arrives 1.5 ms after it.
  b.send(protocol::kCommand, protocol::Command{1, 0, {100, -300}}, 11500);
  EXPECT_EQ(b.fw.motor_pwm(0, 11500), 100);
  EXPECT_EQ(b.fw.motor_pwm(1, 11500), -255);  // clamped
  const protocol::Telemetry second = b.sample(20000, kStill);
  EXPECT_EQ(second.seq, 1u);
  EXPECT_EQ(second.pwm[0], 100);
  EXPECT_EQ(second.command_seq, 1u);
  EXPECT_EQ(second.command_delay_us, 1500u);
  EXPECT_EQ(second.flags, 0);
  // Silence for more than 200 ms: both motors at 0, the flag up, one trip.
  EXPECT_EQ(b.fw.motor_pwm(0, 211600), 0);
  const protocol::Telemetry later = b.sample(220000, kStill);
  EXPECT_EQ(later.pwm[0], 0);
  EXPECT_EQ(later.flags & protocol::kFlagWatchdog, protocol::kFlagWatchdog);
  EXPECT_EQ(later.watchdog_trips, 1);
  // The next valid command resumes.
  b.send(protocol::kCommand, protocol::Command{2, 21, {50, 50}}, 221000);
  EXPECT_EQ(b.fw.motor_pwm(0, 221000), 50);
}

TEST(Firmware, CountsBadFramesAndFlagsThemOnce) {
  Bench b;
  uint8_t wire[protocol::kMaxWire];
  b.send(protocol::kSetup, protocol::Setup{10000, 200, 0, 0}, 0);
  b.fw.take_reply(wire);
  const uint8_t garbage[] = {0x12, 0x34, 0x00, 0x07, 0x00};
  b.send(garbage, sizeof garbage, 100);
  EXPECT_EQ(b.fw.frame_errors(), 2);
  const protocol::Telemetry t = b.sample(10000, kStill);
  EXPECT_EQ(t.flags & protocol::kFlagFrameError, protocol::kFlagFrameError);
  EXPECT_EQ(t.frame_errors, 2);
  EXPECT_EQ(b.sample(20000, kStill).flags & protocol::kFlagFrameError, 0);
}

TEST(Firmware, ReportsTheWheelsAndDecoderErrors) {
  Bench b;
  uint8_t wire[protocol::kMaxWire];
  b.send(protocol::kSetup, protocol::Setup{10000, 200, 0, 0}, 0);
  b.fw.take_reply(wire);
  const WheelSnapshot moving[2] = {{120, 9876, 5, 0}, {-40, 9000, 2, 1}};
  const protocol::Telemetry t = b.sample(10000, moving);
  EXPECT_EQ(t.counts[0], 120);
  EXPECT_EQ(t.counts[1], -40);
  // Edge times count from sample 0 (micros() 10000): 9876 is 124 us before it.
  EXPECT_EQ(t.last_edge_us[0], static_cast<uint32_t>(9876 - 10000));
  EXPECT_EQ(static_cast<int32_t>(t.last_edge_us[0]), -124);
  EXPECT_EQ(t.edges[0], 5);
  EXPECT_EQ(t.decoder_errors, 1);
  EXPECT_EQ(t.flags & protocol::kFlagDecoderError, protocol::kFlagDecoderError);
  EXPECT_EQ(b.sample(20000, moving).flags & protocol::kFlagDecoderError, 0);  // no new one
}

TEST(Firmware, ASecondSetupKeepsTheSampleNumbersGoing) {
  // The host came back without a board reset: the samples go on.
  Bench b;
  uint8_t wire[protocol::kMaxWire];
  b.send(protocol::kSetup, protocol::Setup{10000, 200, 0, 0}, 0);
  b.fw.take_reply(wire);
  b.sample(10000, kStill);
  b.send(protocol::kSetup, protocol::Setup{10000, 200, 0, 0}, 15000);
  b.fw.take_reply(wire);
  const protocol::Telemetry next = b.sample(20000, kStill);
  EXPECT_EQ(next.seq, 1u);
  EXPECT_EQ(next.time_us, 10000u);  // and so do the times
}

TEST(Firmware, ASkippedDeadlineKeepsItsNumber) {
  // Set up at 0 with a 10 ms period: sample k is due at 10 + 10k ms. The
  // loop is busy from 10 ms to 35 ms: at 35 ms it takes sample 1 (due at
  // 20 ms), and sample 2 (30 ms) is a whole period past, so it is skipped.
  Bench b;
  uint8_t wire[protocol::kMaxWire];
  b.send(protocol::kSetup, protocol::Setup{10000, 200, 0, 0}, 0);
  b.fw.take_reply(wire);
  const protocol::Telemetry first = b.sample(10000, kStill);  // sample 0 at 10 ms
  EXPECT_EQ(first.seq, 0u);
  EXPECT_EQ(first.deadlines_missed, 0);
  const protocol::Telemetry late = b.sample(35000, kStill);
  EXPECT_EQ(late.seq, 1u);
  EXPECT_EQ(late.time_us, 10000u);
  EXPECT_EQ(late.deadlines_missed, 1);
  EXPECT_FALSE(b.fw.sample_due(39999));
  const protocol::Telemetry next = b.sample(40000, kStill);
  EXPECT_EQ(next.seq, 3u);  // seq and time agree: 3 * 10 ms after sample 0
  EXPECT_EQ(next.time_us, 30000u);
  EXPECT_EQ(next.deadlines_missed, 1);
}

TEST(Firmware, FlagsADriverFaultWhileTheStatusFlagSaysSo) {
  Bench b;
  uint8_t wire[protocol::kMaxWire];
  b.send(protocol::kSetup, protocol::Setup{10000, 200, 0, 0}, 0);
  b.fw.take_reply(wire);
  EXPECT_EQ(b.sample(10000, kStill).flags & protocol::kFlagDriverFault, 0);
  b.driver_fault = true;
  EXPECT_EQ(b.sample(20000, kStill).flags & protocol::kFlagDriverFault, protocol::kFlagDriverFault);
  EXPECT_EQ(b.sample(30000, kStill).flags & protocol::kFlagDriverFault, protocol::kFlagDriverFault);
  b.driver_fault = false;
  EXPECT_EQ(b.sample(40000, kStill).flags & protocol::kFlagDriverFault, 0);
}

}  // namespace
