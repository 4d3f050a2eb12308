// The ddsbot serial protocol between the Uno's firmware and the host's
// gateway, defined once: the firmware, the gateway and the host tests all
// compile this header. C++11, no Arduino, no STL, no heap.
//
// On the wire a frame is COBS(body) followed by 0x00, where
//   body = version (1) | type (1) | payload (n) | crc16 (2, little endian)
// and the CRC-16/CCITT-FALSE covers version, type and payload. Multi-byte
// fields are little endian. A receiver accepts a frame only if it decodes,
// its CRC matches, its version is kVersion and its payload has the length its
// type defines. Version rule: any change of a payload's layout or meaning
// increments kVersion; the gateway refuses a firmware of another version.
#ifndef DDSBOT_PROTOCOL_H
#define DDSBOT_PROTOCOL_H

#include <stdint.h>

#include "ddsbot_cobs.h"
#include "ddsbot_crc16.h"

namespace ddsbot {
namespace protocol {

#ifdef DDSBOT_PROTOCOL_VERSION
// Only for the test that a gateway refuses a firmware of another version.
const uint8_t kVersion = DDSBOT_PROTOCOL_VERSION;
#else
const uint8_t kVersion = 1;
#endif

// The rate the firmware talks at from boot until a setup asks for another,
// and the rates it can be asked for: those termios can set and a 16 MHz AVR
// makes within 3.5 %.
const uint32_t kBootBaud = 115200UL;
const uint32_t kBauds[] = {9600UL,   19200UL,  38400UL,  57600UL,  115200UL,
                           230400UL, 250000UL, 500000UL, 1000000UL};
const uint8_t kBaudCount = sizeof(kBauds) / sizeof(kBauds[0]);

enum Type : uint8_t {
  kHello = 0x01,      // firmware -> host, at boot and every 500 ms until set up
  kTelemetry = 0x02,  // firmware -> host, one per sample
  kSetupAck = 0x03,   // firmware -> host, answers a setup
  kCommand = 0x81,    // host -> firmware: PWM for both motors
  kSetup = 0x82,      // host -> firmware: sample period, watchdog, inversions, baud
};

// Telemetry flags.
const uint8_t kFlagWatchdog = 1u << 0;      // no valid command in time: motors at 0
const uint8_t kFlagDecoderError = 1u << 1;  // an impossible quadrature step since the last sample
const uint8_t kFlagFrameError = 1u << 2;    // a bad frame from the host since the last sample
const uint8_t kFlagDriverFault = 1u << 3;   // the motor driver's nSF is low: its outputs are off
// Setup flags: a mirrored wheel counts and drives the other way round.
const uint8_t kInvertLeftEncoder = 1u << 0;
const uint8_t kInvertRightEncoder = 1u << 1;
const uint8_t kInvertLeftMotor = 1u << 2;
const uint8_t kInvertRightMotor = 1u << 3;

struct Hello {
  uint8_t firmware_major;
  uint8_t firmware_minor;
  uint8_t reset_cause;  // the AVR's MCUSR at boot: 1 power-on, 2 external, 4 brown-out, 8 watchdog
  uint16_t max_payload;
};

// Times are microseconds of the firmware's clock since sample 0, which the
// first setup after boot starts: sample k is at k * period (a skipped
// deadline keeps its place). So a host that comes back later maps them to
// the same stamps without any state of its own.
struct Telemetry {
  uint32_t seq;               // sample number since the first setup after boot (skips count)
  uint32_t time_us;           // the sample's time
  int32_t counts[2];          // encoder counts, left and right
  uint32_t last_edge_us[2];   // time of each wheel's last encoder edge (may be before 0)
  uint16_t edges[2];          // edges counted since the previous sample
  int16_t pwm[2];             // duty applied now, -255..255, after the watchdog
  uint32_t command_seq;       // the host's seq of the command applied
  uint32_t command_delay_us;  // its arrival after the previous sample's time
  uint8_t flags;
  uint16_t decoder_errors;  // totals since boot
  uint16_t frame_errors;
  uint16_t watchdog_trips;
  uint16_t deadlines_missed;  // samples skipped: the loop was busy past a whole period
};

struct Command {
  uint32_t seq;
  uint32_t answers;  // the telemetry seq this command answers
  int16_t pwm[2];    // -255..255
};

struct Setup {
  uint32_t sample_period_us;
  uint16_t watchdog_ms;
  uint8_t flags;  // kInvert*
  uint32_t baud;  // 0: keep
};

struct SetupAck {
  Setup setup;       // as applied
  uint8_t accepted;  // 0: refused (out of range), nothing changed
};

const uint8_t kHelloSize = 5;
const uint8_t kTelemetrySize = 49;
const uint8_t kCommandSize = 12;
const uint8_t kSetupSize = 11;
const uint8_t kSetupAckSize = kSetupSize + 1;
const uint8_t kMaxPayload = kTelemetrySize;
const uint8_t kMaxBody = kMaxPayload + 4;
// COBS adds one byte, the delimiter another.
const uint8_t kMaxWire = kMaxBody + 2;

// Little-endian field access.
class Writer {
 public:
  explicit Writer(uint8_t* at) : at_(at), size_(0) {}
  void u8(uint8_t v) { at_[size_++] = v; }
  void u16(uint16_t v) {
    u8(static_cast<uint8_t>(v & 0xFFu));
    u8(static_cast<uint8_t>(v >> 8));
  }
  void u32(uint32_t v) {
    u16(static_cast<uint16_t>(v & 0xFFFFu));
    u16(static_cast<uint16_t>(v >> 16));
  }
  void i16(int16_t v) { u16(static_cast<uint16_t>(v)); }
  void i32(int32_t v) { u32(static_cast<uint32_t>(v)); }
  uint8_t size() const { return size_; }

 private:
  uint8_t* at_;
  uint8_t size_;
};

class Reader {
 public:
  explicit Reader(const uint8_t* at) : at_(at) {}
  uint8_t u8() { return *at_++; }
  uint16_t u16() {
    const uint16_t low = u8();
    return static_cast<uint16_t>(low | static_cast<uint16_t>(static_cast<uint16_t>(u8()) << 8));
  }
  uint32_t u32() {
    const uint32_t low = u16();
    return low | (static_cast<uint32_t>(u16()) << 16);
  }
  int16_t i16() { return static_cast<int16_t>(u16()); }
  int32_t i32() { return static_cast<int32_t>(u32()); }

 private:
  const uint8_t* at_;
};

inline void write_payload(Writer& w, const Hello& m) {
  w.u8(m.firmware_major);
  w.u8(m.firmware_minor);
  w.u8(m.reset_cause);
  w.u16(m.max_payload);
}
inline void read_payload(Reader& r, Hello& m) {
  m.firmware_major = r.u8();
  m.firmware_minor = r.u8();
  m.reset_cause = r.u8();
  m.max_payload = r.u16();
}

inline void write_payload(Writer& w, const Telemetry& m) {
  w.u32(m.seq);
  w.u32(m.time_us);
  for (uint8_t i = 0; i < 2; ++i) w.i32(m.counts[i]);
  for (uint8_t i = 0; i < 2; ++i) w.u32(m.last_edge_us[i]);
  for (uint8_t i = 0; i < 2; ++i) w.u16(m.edges[i]);
  for (uint8_t i = 0; i < 2; ++i) w.i16(m.pwm[i]);
  w.u32(m.command_seq);
  w.u32(m.command_delay_us);
  w.u8(m.flags);
  w.u16(m.decoder_errors);
  w.u16(m.frame_errors);
  w.u16(m.watchdog_trips);
  w.u16(m.deadlines_missed);
}
inline void read_payload(Reader& r, Telemetry& m) {
  m.seq = r.u32();
  m.time_us = r.u32();
  for (uint8_t i = 0; i < 2; ++i) m.counts[i] = r.i32();
  for (uint8_t i = 0; i < 2; ++i) m.last_edge_us[i] = r.u32();
  for (uint8_t i = 0; i < 2; ++i) m.edges[i] = r.u16();
  for (uint8_t i = 0; i < 2; ++i) m.pwm[i] = r.i16();
  m.command_seq = r.u32();
  m.command_delay_us = r.u32();
  m.flags = r.u8();
  m.decoder_errors = r.u16();
  m.frame_errors = r.u16();
  m.watchdog_trips = r.u16();
  m.deadlines_missed = r.u16();
}

inline void write_payload(Writer& w, const Command& m) {
  w.u32(m.seq);
  w.u32(m.answers);
  for (uint8_t i = 0; i < 2; ++i) w.i16(m.pwm[i]);
}
inline void read_payload(Reader& r, Command& m) {
  m.seq = r.u32();
  m.answers = r.u32();
  for (uint8_t i = 0; i < 2; ++i) m.pwm[i] = r.i16();
}

inline void write_payload(Writer& w, const Setup& m) {
  w.u32(m.sample_period_us);
  w.u16(m.watchdog_ms);
  w.u8(m.flags);
  w.u32(m.baud);
}
inline void read_payload(Reader& r, Setup& m) {
  m.sample_period_us = r.u32();
  m.watchdog_ms = r.u16();
  m.flags = r.u8();
  m.baud = r.u32();
}

inline void write_payload(Writer& w, const SetupAck& m) {
  write_payload(w, m.setup);
  w.u8(m.accepted);
}
inline void read_payload(Reader& r, SetupAck& m) {
  read_payload(r, m.setup);
  m.accepted = r.u8();
}

inline uint8_t payload_size(uint8_t type) {
  switch (type) {
    case kHello:
      return kHelloSize;
    case kTelemetry:
      return kTelemetrySize;
    case kSetupAck:
      return kSetupAckSize;
    case kCommand:
      return kCommandSize;
    case kSetup:
      return kSetupSize;
    default:
      return 0xFF;  // unknown
  }
}

// Builds the wire bytes of one message (COBS and the trailing 0x00) into
// `out`, which must hold kMaxWire. Returns their number.
template <typename Message>
uint8_t encode_frame(uint8_t type, const Message& message, uint8_t* out) {
  uint8_t body[kMaxBody];
  body[0] = kVersion;
  body[1] = type;
  Writer w(body + 2);
  write_payload(w, message);
  uint8_t length = static_cast<uint8_t>(2 + w.size());
  const uint16_t crc = crc16(body, length);
  body[length++] = static_cast<uint8_t>(crc & 0xFFu);
  body[length++] = static_cast<uint8_t>(crc >> 8);
  const uint8_t encoded = cobs_encode(body, length, out);
  out[encoded] = 0;
  return static_cast<uint8_t>(encoded + 1);
}

enum class Decoded : uint8_t {
  nothing,      // no complete frame yet
  frame,        // type() and payload() describe a valid frame
  bad_cobs,     // not a COBS frame (noise, a cut frame)
  bad_crc,      // the checksum does not match
  bad_version,  // a valid frame of another protocol version: see version()
  bad_length,   // an unknown type, or a payload of the wrong length
  overflow,     // more bytes than any frame before a delimiter: dropped
};

// Takes the byte stream one byte at a time and says, at each delimiter,
// whether a valid frame ended there. Garbage costs one bad result and is
// left behind at the next 0x00.
class FrameDecoder {
 public:
  FrameDecoder() : size_(0), overflowed_(false), body_size_(0) {}

  Decoded feed(uint8_t byte) {
    if (byte != 0) {
      if (size_ < kMaxWire) {
        encoded_[size_++] = byte;
      } else {
        overflowed_ = true;
      }
      return Decoded::nothing;
    }
    const uint8_t size = size_;
    const bool overflowed = overflowed_;
    size_ = 0;
    overflowed_ = false;
    if (overflowed) return Decoded::overflow;
    if (size == 0) return Decoded::nothing;  // back-to-back delimiters
    const int16_t decoded = cobs_decode(encoded_, size, body_);
    if (decoded < 4) return Decoded::bad_cobs;
    body_size_ = static_cast<uint8_t>(decoded);
    const uint16_t crc = static_cast<uint16_t>(
        body_[body_size_ - 2] |
        static_cast<uint16_t>(static_cast<uint16_t>(body_[body_size_ - 1]) << 8));
    if (crc16(body_, static_cast<uint8_t>(body_size_ - 2)) != crc) return Decoded::bad_crc;
    if (body_[0] != kVersion) return Decoded::bad_version;
    if (payload_size(body_[1]) != body_size_ - 4) return Decoded::bad_length;
    return Decoded::frame;
  }

  uint8_t version() const { return body_[0]; }
  uint8_t type() const { return body_[1]; }
  template <typename Message>
  void payload(Message& message) const {
    Reader r(body_ + 2);
    read_payload(r, message);
  }

 private:
  uint8_t encoded_[kMaxWire];
  uint8_t size_;
  bool overflowed_;
  uint8_t body_[kMaxWire];
  uint8_t body_size_;
};

}  // namespace protocol
}  // namespace ddsbot

#endif
