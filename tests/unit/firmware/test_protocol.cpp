// The serial protocol: CRC and COBS against known values, every message
// round trip, and what the decoder refuses: bit flips, cut frames, garbage.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "ddsbot_protocol.h"

namespace {

using namespace ddsbot::protocol;

std::vector<uint8_t> wire_of(const Telemetry& t) {
  uint8_t out[kMaxWire];
  const uint8_t size = encode_frame(kTelemetry, t, out);
  return std::vector<uint8_t>(out, out + size);
}

Telemetry sample_telemetry(uint32_t seq) {
  Telemetry t{};
  t.seq = seq;
  t.time_us = 0x00000100u + seq;  // bytes with zeros, so COBS has work to do
  t.counts[0] = -123456;
  t.counts[1] = 0x7FFFFFFF;
  t.last_edge_us[0] = 0xFFFFFFFFu;
  t.last_edge_us[1] = 0;
  t.edges[0] = 7;
  t.edges[1] = 0;
  t.pwm[0] = -255;
  t.pwm[1] = 128;
  t.command_seq = seq - 1;
  t.command_delay_us = 1234;
  t.flags = kFlagWatchdog | kFlagFrameError;
  t.decoder_errors = 2;
  t.frame_errors = 3;
  t.watchdog_trips = 4;
  t.deadlines_missed = 0x0500;
  return t;
}

// Feeds bytes; returns the results other than `nothing`.
std::vector<Decoded> feed(FrameDecoder& decoder, const std::vector<uint8_t>& bytes) {
  std::vector<Decoded> results;
  for (uint8_t b : bytes) {
    const Decoded d = decoder.feed(b);
    if (d != Decoded::nothing) results.push_back(d);
  }
  return results;
}

TEST(Crc16, IsCcittFalse) {
  // The catalogued check value of CRC-16/CCITT-FALSE for "123456789".
  const char* check = "123456789";
  EXPECT_EQ(crc16(reinterpret_cast<const uint8_t*>(check), 9), 0x29B1);
  EXPECT_EQ(crc16(nullptr, 0), 0xFFFF);
}

TEST(Cobs, KnownEncodingsAndRoundTrips) {
  // From the COBS paper's examples: 00 -> 01 01; 11 22 00 33 -> 03 11 22 02 33.
  const uint8_t zero[] = {0x00};
  uint8_t out[8];
  ASSERT_EQ(cobs_encode(zero, 1, out), 2);
  EXPECT_EQ(out[0], 0x01);
  EXPECT_EQ(out[1], 0x01);
  const uint8_t mixed[] = {0x11, 0x22, 0x00, 0x33};
  ASSERT_EQ(cobs_encode(mixed, 4, out), 5);
  const uint8_t expected[] = {0x03, 0x11, 0x22, 0x02, 0x33};
  EXPECT_EQ(std::memcmp(out, expected, 5), 0);
  uint8_t back[8];
  ASSERT_EQ(cobs_decode(out, 5, back), 4);
  EXPECT_EQ(std::memcmp(back, mixed, 4), 0);
  // A zero inside, or a code running past the end, is not COBS.
  const uint8_t inner_zero[] = {0x03, 0x11, 0x00};
  EXPECT_EQ(cobs_decode(inner_zero, 3, back), -1);
  const uint8_t overrun[] = {0x05, 0x11};
  EXPECT_EQ(cobs_decode(overrun, 2, back), -1);
}

TEST(Frames, EveryMessageRoundTrips) {
  FrameDecoder decoder;
  const Telemetry t = sample_telemetry(42);
  std::vector<Decoded> results = feed(decoder, wire_of(t));
  ASSERT_EQ(results, std::vector<Decoded>{Decoded::frame});
  ASSERT_EQ(decoder.type(), kTelemetry);
  Telemetry back{};
  decoder.payload(back);
  EXPECT_EQ(back.seq, 42u);
  EXPECT_EQ(back.counts[0], -123456);
  EXPECT_EQ(back.counts[1], 0x7FFFFFFF);
  EXPECT_EQ(back.last_edge_us[0], 0xFFFFFFFFu);
  EXPECT_EQ(back.pwm[0], -255);
  EXPECT_EQ(back.pwm[1], 128);
  EXPECT_EQ(back.command_delay_us, 1234u);
  EXPECT_EQ(back.flags, kFlagWatchdog | kFlagFrameError);
  EXPECT_EQ(back.watchdog_trips, 4);
  EXPECT_EQ(back.deadlines_missed, 0x0500);

  uint8_t out[kMaxWire];
  const Command command{7, 41, {-12, 255}};
  ASSERT_EQ(feed(decoder, std::vector<uint8_t>(out, out + encode_frame(kCommand, command, out))),
            std::vector<Decoded>{Decoded::frame});
  Command c{};
  decoder.payload(c);
  EXPECT_EQ(c.seq, 7u);
  EXPECT_EQ(c.answers, 41u);
  EXPECT_EQ(c.pwm[0], -12);
  EXPECT_EQ(c.pwm[1], 255);

  const ddsbot::protocol::Setup setup{5000, 150, kInvertRightEncoder | kInvertRightMotor, 1000000};
  feed(decoder, std::vector<uint8_t>(out, out + encode_frame(kSetup, setup, out)));
  ddsbot::protocol::Setup s{};
  decoder.payload(s);
  EXPECT_EQ(s.sample_period_us, 5000u);
  EXPECT_EQ(s.watchdog_ms, 150);
  EXPECT_EQ(s.flags, kInvertRightEncoder | kInvertRightMotor);
  EXPECT_EQ(s.baud, 1000000u);

  const Hello hello{1, 2, 8, kMaxPayload};
  feed(decoder, std::vector<uint8_t>(out, out + encode_frame(kHello, hello, out)));
  EXPECT_EQ(decoder.type(), kHello);
  Hello h{};
  decoder.payload(h);
  EXPECT_EQ(h.reset_cause, 8);
  EXPECT_EQ(h.max_payload, kMaxPayload);
}

TEST(Frames, TheLargestFrameFitsItsBudget) {
  // 49 payload + version + type + CRC = 53; COBS + 1; the delimiter + 1 = 55:
  // 4.77 ms at 115200 baud (10 bits per byte), 0.55 ms at 1 Mbaud.
  EXPECT_EQ(wire_of(sample_telemetry(1)).size(), 55u);
  EXPECT_EQ(kMaxWire, 55);
}

TEST(Frames, EverySingleBitFlipIsRejected) {
  const std::vector<uint8_t> wire = wire_of(sample_telemetry(99));
  for (std::size_t byte = 0; byte + 1 < wire.size(); ++byte) {  // the delimiter too, below
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<uint8_t> flipped = wire;
      flipped[byte] = static_cast<uint8_t>(flipped[byte] ^ (1u << bit));
      FrameDecoder decoder;
      for (Decoded d : feed(decoder, flipped)) {
        EXPECT_NE(d, Decoded::frame) << "byte " << byte << " bit " << bit;
      }
    }
  }
  // A flipped delimiter joins the frame to the next one: neither is accepted.
  std::vector<uint8_t> joined = wire;
  joined.back() = 0x01;
  joined.insert(joined.end(), wire.begin(), wire.end());
  FrameDecoder decoder;
  for (Decoded d : feed(decoder, joined)) EXPECT_NE(d, Decoded::frame);
}

TEST(Frames, TruncatedFramesAreRejectedAndTheNextOneIsRead) {
  const std::vector<uint8_t> wire = wire_of(sample_telemetry(5));
  FrameDecoder decoder;
  for (std::size_t cut = 1; cut + 1 < wire.size(); ++cut) {
    std::vector<uint8_t> bytes(wire.begin(), wire.begin() + static_cast<long>(cut));
    bytes.push_back(0);  // the line broke; the next delimiter arrives
    for (Decoded d : feed(decoder, bytes)) EXPECT_NE(d, Decoded::frame) << "cut at " << cut;
    EXPECT_EQ(feed(decoder, wire), std::vector<Decoded>{Decoded::frame}) << "after cut " << cut;
  }
}

TEST(Frames, GarbageIsLeftBehindAtTheNextDelimiter) {
  FrameDecoder decoder;
  std::vector<uint8_t> bytes(200, 0x5A);  // no delimiter: an overflow
  bytes.push_back(0);
  const std::vector<uint8_t> wire = wire_of(sample_telemetry(6));
  bytes.insert(bytes.end(), wire.begin(), wire.end());
  EXPECT_EQ(feed(decoder, bytes), (std::vector<Decoded>{Decoded::overflow, Decoded::frame}));
}

TEST(Frames, AnotherProtocolVersionIsNamed) {
  // Same layout, version byte changed, CRC recomputed: a valid frame of v2.
  uint8_t body[kMaxBody] = {static_cast<uint8_t>(kVersion + 1), kHello, 1, 0, 0, kMaxPayload, 0};
  const uint16_t crc = crc16(body, 7);
  body[7] = static_cast<uint8_t>(crc & 0xFF);
  body[8] = static_cast<uint8_t>(crc >> 8);
  uint8_t out[kMaxWire];
  const uint8_t size = cobs_encode(body, 9, out);
  out[size] = 0;
  FrameDecoder decoder;
  EXPECT_EQ(feed(decoder, std::vector<uint8_t>(out, out + size + 1)),
            std::vector<Decoded>{Decoded::bad_version});
  EXPECT_EQ(decoder.version(), kVersion + 1);
}

TEST(Frames, AMillionRandomBytesNeverYieldAFrameThatWasNotSent) {
  // Random bytes with valid telemetry frames mixed in: the decoder neither
  // crashes nor hangs, accepts every sent frame that was not cut into, and
  // nothing else.
  std::mt19937 random(12345);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> gap(0, 400);
  FrameDecoder decoder;
  std::vector<uint32_t> sent;
  std::vector<uint32_t> accepted;
  std::size_t fed = 0;
  uint32_t seq = 0;
  while (fed < 1'000'000) {
    const int noise = gap(random);
    for (int i = 0; i < noise; ++i, ++fed) {
      if (decoder.feed(static_cast<uint8_t>(byte(random))) == Decoded::frame) {
        accepted.push_back(0xFFFFFFFFu);  // from noise alone: must not happen
      }
    }
    // A delimiter first, so that the noise does not run into the frame.
    decoder.feed(0);
    const std::vector<uint8_t> wire = wire_of(sample_telemetry(seq));
    sent.push_back(seq++);
    for (uint8_t b : wire) {
      ++fed;
      if (decoder.feed(b) == Decoded::frame) {
        Telemetry t{};
        decoder.payload(t);
        accepted.push_back(t.seq);
      }
    }
  }
  EXPECT_EQ(accepted, sent);
  EXPECT_GT(sent.size(), 3500u);  // 1e6 bytes / (200 noise + 54) per frame: about 3900
}

}  // namespace
