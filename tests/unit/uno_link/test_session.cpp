// The gateway's link protocol without I/O: set-up, telemetry, timeouts, and
// what it makes of garbage and of a firmware of another version.
#include <gtest/gtest.h>

#include <vector>

#include "ddsbot_uno_link/session.hpp"

namespace {

using namespace ddsbot;
using gateway::LinkState;
using gateway::Session;
using gateway::SessionOutput;

constexpr std::int64_t kMs = 1'000'000;

gateway::SessionParams params() {
  gateway::SessionParams p;
  p.sample_period_us = 10000;
  p.watchdog_ms = 200;
  p.flags = protocol::kInvertRightEncoder;
  p.baud = 0;
  p.hello_timeout_ns = 3000 * kMs;
  p.ack_timeout_ns = 200 * kMs;
  p.silence_timeout_ns = 500 * kMs;
  return p;
}

template <typename Message>
std::vector<std::uint8_t> frame(std::uint8_t type, const Message& m) {
  std::uint8_t wire[protocol::kMaxWire];
  return std::vector<std::uint8_t>(wire, wire + protocol::encode_frame(type, m, wire));
}

SessionOutput feed(Session& s, const std::vector<std::uint8_t>& bytes, std::int64_t now_ns) {
  return s.on_bytes(bytes.data(), bytes.size(), now_ns);
}

// The link thread ticks the session every 10 ms: from (exclusive) to `to_ns`
// (inclusive), the outputs merged (bytes sent in order, the first close).
SessionOutput tick_until(Session& s, std::int64_t from_ns, std::int64_t to_ns) {
  SessionOutput merged;
  for (std::int64_t t = std::min(from_ns + 10 * kMs, to_ns); t <= to_ns;
       t = t == to_ns ? to_ns + 1 : std::min(t + 10 * kMs, to_ns)) {
    const SessionOutput out = s.on_tick(t);
    merged.send.insert(merged.send.end(), out.send.begin(), out.send.end());
    if (out.close && !merged.close) {
      merged.close = true;
      merged.why = out.why;
    }
  }
  return merged;
}

// The frame types a firmware would decode from `bytes`.
std::vector<std::uint8_t> sent_types(const std::vector<std::uint8_t>& bytes,
                                     protocol::Setup* setup = nullptr) {
  protocol::FrameDecoder d;
  std::vector<std::uint8_t> types;
  for (std::uint8_t b : bytes) {
    if (d.feed(b) == protocol::Decoded::frame) {
      types.push_back(d.type());
      if (setup != nullptr && d.type() == protocol::kSetup) d.payload(*setup);
    }
  }
  return types;
}

protocol::Telemetry telemetry(std::uint32_t seq) {
  protocol::Telemetry t{};
  t.seq = seq;
  t.time_us = 10000 * seq;
  return t;
}

Session linked_session() {
  Session s(params());
  s.opened(0);
  feed(s, frame(protocol::kHello, protocol::Hello{1, 0, 2, protocol::kMaxPayload}), 1 * kMs);
  protocol::SetupAck ack{};
  ack.setup = protocol::Setup{10000, 200, protocol::kInvertRightEncoder, 0};
  ack.accepted = 1;
  feed(s, frame(protocol::kSetupAck, ack), 2 * kMs);
  EXPECT_EQ(s.state(), LinkState::linked);
  return s;
}

TEST(Session, AHelloIsAnsweredWithTheSetup) {
  Session s(params());
  s.opened(0);
  EXPECT_EQ(s.state(), LinkState::waiting_hello);
  const SessionOutput out =
      feed(s, frame(protocol::kHello, protocol::Hello{1, 0, 2, protocol::kMaxPayload}), kMs);
  protocol::Setup setup{};
  EXPECT_EQ(sent_types(out.send, &setup), std::vector<std::uint8_t>{protocol::kSetup});
  EXPECT_EQ(setup.sample_period_us, 10000u);
  EXPECT_EQ(setup.watchdog_ms, 200);
  EXPECT_EQ(setup.flags, protocol::kInvertRightEncoder);
  EXPECT_TRUE(out.board_reset);
  EXPECT_EQ(s.state(), LinkState::waiting_ack);
  EXPECT_EQ(s.hello().reset_cause, 2);
}

TEST(Session, TelemetryOnlyOnceLinked) {
  Session s = linked_session();
  std::vector<std::uint8_t> bytes = frame(protocol::kTelemetry, telemetry(0));
  const std::vector<std::uint8_t> second = frame(protocol::kTelemetry, telemetry(1));
  bytes.insert(bytes.end(), second.begin(), second.end());
  const SessionOutput out = feed(s, bytes, 12 * kMs);
  ASSERT_EQ(out.samples.size(), 2u);
  EXPECT_EQ(out.samples[1].seq, 1u);
  EXPECT_EQ(s.counters().frames, 4u);  // hello, ack, two samples
}

TEST(Session, ABoardThatKeptRunningIsSetUpAgainFromItsTelemetry) {
  // The port came back without a reset: no hello, samples straight away.
  Session s(params());
  s.opened(0);
  const SessionOutput out = feed(s, frame(protocol::kTelemetry, telemetry(77)), kMs);
  EXPECT_EQ(sent_types(out.send), std::vector<std::uint8_t>{protocol::kSetup});
  EXPECT_FALSE(out.board_reset);
  EXPECT_TRUE(out.samples.empty());
}

TEST(Session, GarbageIsCountedAndTheLinkGoesOn) {
  Session s = linked_session();
  std::vector<std::uint8_t> bytes = {0x13, 0x37, 0x00, 0xFF, 0x00};
  std::vector<std::uint8_t> corrupt = frame(protocol::kTelemetry, telemetry(3));
  corrupt[10] ^= 0x40;  // one bit
  bytes.insert(bytes.end(), corrupt.begin(), corrupt.end());
  const std::vector<std::uint8_t> good = frame(protocol::kTelemetry, telemetry(4));
  bytes.insert(bytes.end(), good.begin(), good.end());
  const SessionOutput out = feed(s, bytes, 20 * kMs);
  ASSERT_EQ(out.samples.size(), 1u);
  EXPECT_EQ(out.samples[0].seq, 4u);
  EXPECT_EQ(s.counters().framing_errors + s.counters().crc_errors, 3u);
  EXPECT_FALSE(out.close);
}

TEST(Session, AnotherProtocolVersionClosesWithTheReason) {
  Session s(params());
  s.opened(0);
  std::uint8_t body[16] = {static_cast<std::uint8_t>(protocol::kVersion + 1),
                           protocol::kHello,
                           1,
                           0,
                           0,
                           protocol::kMaxPayload,
                           0};
  const std::uint16_t crc = protocol::crc16(body, 7);
  body[7] = static_cast<std::uint8_t>(crc & 0xFF);
  body[8] = static_cast<std::uint8_t>(crc >> 8);
  std::uint8_t wire[20];
  const std::uint8_t size = protocol::cobs_encode(body, 9, wire);
  wire[size] = 0;
  const SessionOutput out = s.on_bytes(wire, size + 1u, kMs);
  EXPECT_TRUE(out.close);
  EXPECT_EQ(out.why,
            "the firmware speaks protocol version 2, this gateway 1: flash firmware/ddsbot_uno "
            "from this tree");
  EXPECT_EQ(s.counters().version_errors, 1u);
}

TEST(Session, SilenceEndsEachState) {
  Session quiet(params());
  quiet.opened(0);
  EXPECT_FALSE(tick_until(quiet, 0, 3000 * kMs).close);  // the Uno's bootloader may take a while
  const SessionOutput no_hello = quiet.on_tick(3001 * kMs);
  EXPECT_TRUE(no_hello.close);
  EXPECT_EQ(no_hello.why,
            "no hello from the firmware: is firmware/ddsbot_uno flashed, and is this its port?");

  Session s = linked_session();  // linked at 2 ms
  EXPECT_FALSE(tick_until(s, 2 * kMs, 502 * kMs).close);
  const SessionOutput lost = s.on_tick(503 * kMs);
  EXPECT_TRUE(lost.close);
  EXPECT_EQ(s.counters().link_losses, 1u);
}

TEST(Session, AStoppedMachineIsNoSilenceOfTheFirmware) {
  // A loaded virtual machine stopped every process for a second (the
  // simulated board too): 1 s between two ticks counts as one 100 ms slice
  // of the 500 ms silence allowed, so the link stays up. Silence that the
  // gateway lives through, tick by tick, still ends it.
  Session s = linked_session();  // linked at 2 ms
  EXPECT_FALSE(s.on_tick(1002 * kMs).close);
  EXPECT_FALSE(tick_until(s, 1002 * kMs, 1302 * kMs).close);  // 100 + 300 ms of silence
  EXPECT_TRUE(tick_until(s, 1302 * kMs, 1412 * kMs).close);   // past 500 ms
}

TEST(Session, AnUnansweredSetupIsSentThreeTimesThenGivenUp) {
  Session s(params());
  s.opened(0);
  feed(s, frame(protocol::kHello, protocol::Hello{1, 0, 0, protocol::kMaxPayload}), 0);
  EXPECT_EQ(sent_types(tick_until(s, 0, 201 * kMs).send),
            std::vector<std::uint8_t>{protocol::kSetup});
  EXPECT_EQ(sent_types(tick_until(s, 201 * kMs, 402 * kMs).send),
            std::vector<std::uint8_t>{protocol::kSetup});
  const SessionOutput out = tick_until(s, 402 * kMs, 603 * kMs);
  EXPECT_TRUE(out.close);
  EXPECT_EQ(out.why, "the firmware did not acknowledge the setup");
}

TEST(Session, ASecondHelloIsABoardReset) {
  Session s = linked_session();
  const SessionOutput out =
      feed(s, frame(protocol::kHello, protocol::Hello{1, 0, 8, protocol::kMaxPayload}), 50 * kMs);
  EXPECT_TRUE(out.board_reset);
  EXPECT_EQ(s.counters().board_resets, 1u);
  EXPECT_EQ(s.state(), LinkState::waiting_ack);
  EXPECT_EQ(s.hello().reset_cause, 8);  // the AVR watchdog reset it
}

}  // namespace

namespace {

TEST(ResetCause, NamesEachMcusrBit) {
  using ddsbot::gateway::describe_reset_cause;
  EXPECT_EQ(describe_reset_cause(0x01), "power-on");
  EXPECT_EQ(describe_reset_cause(0x08), "the watchdog (the firmware's loop hung)");
  // 0x06: EXTRF and BORF at once.
  EXPECT_EQ(describe_reset_cause(0x06),
            "the reset pin (or the port being opened), a brown-out (the supply sagged)");
  EXPECT_EQ(describe_reset_cause(0x00), "unknown (the bootloader cleared the cause)");
}

}  // namespace
