// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final
// xor): check value 0x29B1 for "123456789". Bitwise, not table-driven: a
// 512-byte table would cost a quarter of the Uno's RAM.
#ifndef DDSBOT_CRC16_H
#define DDSBOT_CRC16_H

#include <stdint.h>

namespace ddsbot {
namespace protocol {

inline uint16_t crc16_update(uint16_t crc, uint8_t byte) {
  crc = static_cast<uint16_t>(crc ^ static_cast<uint16_t>(static_cast<uint16_t>(byte) << 8));
  for (uint8_t bit = 0; bit < 8; ++bit) {
    crc = (crc & 0x8000u) != 0 ? static_cast<uint16_t>((crc << 1) ^ 0x1021u)
                               : static_cast<uint16_t>(crc << 1);
  }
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
