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

namespace {
// GF(2) polynomials mod P in the reflected layout of the CRC register: bit 31 holds x^0, bit 0
// x^31. Processing one zero bit multiplies the register by x: a right shift, reduced by P.
std::uint32_t timesX(std::uint32_t v) { return (v >> 1) ^ ((v & 1u) ? 0xEDB88320u : 0u); }
std::uint32_t gfMul(std::uint32_t a, std::uint32_t b) {
  std::uint32_t r = 0;
  for (int k = 0; k < 32 && a; ++k) {
    if (a & (0x80000000u >> k)) {
      r ^= b;
      a &= ~(0x80000000u >> k);
    }
    b = timesX(b);
  }
  return r;
}
// x^(8 * 2^j) mod P for j = 0..63: squaring the previous one.
struct ZeroBytePowers {
  std::array<std::uint32_t, 64> p{};
  ZeroBytePowers() {
    std::uint32_t x8 = 0x80000000u;  // x^0
    for (int k = 0; k < 8; ++k) x8 = timesX(x8);
    p[0] = x8;
    for (int j = 1; j < 64; ++j) p[j] = gfMul(p[j - 1], p[j - 1]);
  }
};
}  // namespace

std::uint32_t crc32Combine(std::uint32_t crcA, std::uint32_t crcB, std::uint64_t lenB) {
  // The register after A, run through the lenB bytes of B, is Z(~crcA) ^ raw(B) with Z = times
  // x^(8 lenB) and raw(B) the register B gives from 0; crcB = ~(Z(~0) ^ raw(B)). Eliminating
  // raw(B): CRC(A B) = Z(~crcA) ^ Z(~0) ^ crcB = Z(crcA) ^ crcB (Z is linear).
  static const ZeroBytePowers pw;
  // The power of the last length is kept: a scan meets the same length many times.
  thread_local std::uint64_t lastLen = ~std::uint64_t{0};
  thread_local std::uint32_t lastZ = 0;
  if (lenB != lastLen) {
    lastLen = lenB;
    std::uint32_t z = 0x80000000u;  // x^0
    for (int j = 0; lenB; ++j, lenB >>= 1)
      if (lenB & 1u) z = gfMul(z, pw.p[static_cast<std::size_t>(j)]);
    lastZ = z;
  }
  return gfMul(lastZ, crcA) ^ crcB;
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
