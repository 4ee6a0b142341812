// SPDX-License-Identifier: GPL-3.0-or-later
#include "link/link_crc.h"

#include <array>

namespace starcal::link {
namespace {

constexpr std::array<std::uint16_t, 256> makeCrc16Table() {
  std::array<std::uint16_t, 256> t{};
  for (unsigned i = 0; i < 256; ++i) {
    std::uint16_t c = static_cast<std::uint16_t>(i << 8);
    for (int k = 0; k < 8; ++k) c = static_cast<std::uint16_t>((c & 0x8000) ? (c << 1) ^ 0x1021 : (c << 1));
    t[i] = c;
  }
  return t;
}

// Slicing-by-8 tables for the reflected CRC-32: T[0] is the classic byte table,
// T[k][i] = (T[k-1][i] >> 8) ^ T[0][T[k-1][i] & 0xFF].
constexpr std::array<std::array<std::uint32_t, 256>, 8> makeCrc32Tables() {
  std::array<std::array<std::uint32_t, 256>, 8> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : (c >> 1);
    t[0][i] = c;
  }
  for (int k = 1; k < 8; ++k)
    for (std::uint32_t i = 0; i < 256; ++i) t[k][i] = (t[k - 1][i] >> 8) ^ t[0][t[k - 1][i] & 0xFFu];
  return t;
}

constexpr auto kCrc16Table = makeCrc16Table();
constexpr auto kCrc32Tables = makeCrc32Tables();

}  // namespace

std::uint16_t crc16CcittFalse(const std::uint8_t* data, std::size_t n, std::uint16_t crc) {
  for (std::size_t i = 0; i < n; ++i)
    crc = static_cast<std::uint16_t>((crc << 8) ^ kCrc16Table[((crc >> 8) ^ data[i]) & 0xFFu]);
  return crc;
}

std::uint32_t crc32Ieee(const std::uint8_t* data, std::size_t n, std::uint32_t crc) {
  const auto& T = kCrc32Tables;
  crc = ~crc;
  // Byte-wise assembly of the 32-bit words keeps this independent of host endianness.
  while (n >= 8) {
    const std::uint32_t a = crc ^ (std::uint32_t(data[0]) | std::uint32_t(data[1]) << 8 | std::uint32_t(data[2]) << 16 |
                                   std::uint32_t(data[3]) << 24);
    crc = T[7][a & 0xFF] ^ T[6][(a >> 8) & 0xFF] ^ T[5][(a >> 16) & 0xFF] ^ T[4][a >> 24] ^ T[3][data[4]] ^
          T[2][data[5]] ^ T[1][data[6]] ^ T[0][data[7]];
    data += 8;
    n -= 8;
  }
  while (n--) crc = (crc >> 8) ^ T[0][(crc ^ *data++) & 0xFFu];
  return ~crc;
}

std::uint16_t crc16CcittFalseBitwise(const std::uint8_t* data, std::size_t n) {
  std::uint16_t crc = 0xFFFF;
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= static_cast<std::uint16_t>(data[i] << 8);
    for (int k = 0; k < 8; ++k) crc = static_cast<std::uint16_t>((crc & 0x8000) ? (crc << 1) ^ 0x1021 : (crc << 1));
  }
  return crc;
}

std::uint32_t crc32IeeeBitwise(const std::uint8_t* data, std::size_t n) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc & 1u) ? (crc >> 1) ^ 0xEDB88320u : (crc >> 1);
  }
  return ~crc;
}

}  // namespace starcal::link
