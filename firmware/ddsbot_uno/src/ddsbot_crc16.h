// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final
// xor): check value 0x29B1 for "123456789". Four bits at a time from a
// 16-entry table: a byte-wide table would take 512 bytes, a quarter of the
// Uno's RAM, and bit by bit costs the firmware a fifth of its time per sample.
#ifndef DDSBOT_CRC16_H
#define DDSBOT_CRC16_H

#include <stdint.h>

namespace ddsbot {
namespace protocol {

// kNibble[n] is the CRC register's change for the top nibble n.
static const uint16_t kCrc16Nibble[16] = {0x0000, 0x1021, 0x2042, 0x3063, 0x4084, 0x50A5,
                                          0x60C6, 0x70E7, 0x8108, 0x9129, 0xA14A, 0xB16B,
                                          0xC18C, 0xD1AD, 0xE1CE, 0xF1EF};

inline uint16_t crc16_update(uint16_t crc, uint8_t byte) {
  crc = static_cast<uint16_t>((crc << 4) ^ kCrc16Nibble[((crc >> 12) ^ (byte >> 4)) & 0x0Fu]);
  crc = static_cast<uint16_t>((crc << 4) ^ kCrc16Nibble[((crc >> 12) ^ (byte & 0x0Fu)) & 0x0Fu]);
  return crc;
}

inline uint16_t crc16(const uint8_t* data, uint8_t length) {
  uint16_t crc = 0xFFFFu;
  for (uint8_t i = 0; i < length; ++i) crc = crc16_update(crc, data[i]);
  return crc;
}

}  // namespace protocol
}  // namespace ddsbot

#endif
