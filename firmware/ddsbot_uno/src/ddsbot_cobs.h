// Consistent Overhead Byte Stuffing: a frame of up to 254 bytes becomes one
// byte longer and holds no zero, so a single 0x00 delimits frames and a
// receiver that starts mid-stream (or after garbage) resynchronizes at the
// next zero.
#ifndef DDSBOT_COBS_H
#define DDSBOT_COBS_H

#include <stdint.h>

namespace ddsbot {
namespace protocol {

// Encodes `length` (<= 254) bytes into `out`, which must hold length + 1.
// Returns the encoded length (no delimiter).
inline uint8_t cobs_encode(const uint8_t* in, uint8_t length, uint8_t* out) {
  uint8_t code_at = 0;
  uint8_t code = 1;
  uint8_t written = 1;
  for (uint8_t i = 0; i < length; ++i) {
    if (in[i] == 0) {
      out[code_at] = code;
      code_at = written++;
      code = 1;
    } else {
      out[written++] = in[i];
      ++code;
    }
  }
  out[code_at] = code;
  return written;
}

// Decodes `length` encoded bytes (no delimiter) into `out` (room for
// length - 1). Returns the decoded length, or -1 if the input is not COBS
// (a zero inside, or a code that runs past the end).
inline int16_t cobs_decode(const uint8_t* in, uint8_t length, uint8_t* out) {
  if (length == 0) return -1;
  uint8_t read = 0;
  uint8_t written = 0;
  while (read < length) {
    const uint8_t code = in[read++];
    if (code == 0) return -1;
    for (uint8_t i = 1; i < code; ++i) {
      if (read >= length || in[read] == 0) return -1;
      out[written++] = in[read++];
    }
    // A code below 0xFF stands for a zero, except after the last group.
    if (code != 0xFF && read < length) out[written++] = 0;
  }
  return written;
}

}  // namespace protocol
}  // namespace ddsbot

#endif
