// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file link_crc.h
/// The two checksums of the live-link frame (docs/protocol.md, section "Checksums").
///
/// CRC-16/CCITT-FALSE: poly 0x1021, init 0xFFFF, not reflected, xorout 0x0000,
///   check("123456789") = 0x29B1.
/// CRC-32/ISO-HDLC (the IEEE 802.3 / zlib CRC): poly 0x04C11DB7 reflected (0xEDB88320),
///   init 0xFFFFFFFF, xorout 0xFFFFFFFF, check("123456789") = 0xCBF43926.
#include <cstddef>
#include <cstdint>

namespace starcal::link {

/// CRC-16/CCITT-FALSE of n bytes. Pass the previous result as crc to continue a running CRC.
std::uint16_t crc16CcittFalse(const std::uint8_t* data, std::size_t n, std::uint16_t crc = 0xFFFF);

/// CRC-32/ISO-HDLC of n bytes (slicing-by-8). To continue, pass the previous result as crc.
std::uint32_t crc32Ieee(const std::uint8_t* data, std::size_t n, std::uint32_t crc = 0);

/// CRC-32/ISO-HDLC of the concatenation A B from crcA = CRC(A), crcB = CRC(B) and B's length:
/// crcA advanced through lenB zero bytes (a GF(2) product with x^(8 lenB) mod P, O(log lenB)),
/// XOR crcB. So the CRC of bytes [a, b) follows from the running CRCs C(a), C(b) of a prefix:
/// CRC([a, b)) = C(b) ^ crc32Combine(C(a), 0, b - a). The derivation is in recording.cpp.
std::uint32_t crc32Combine(std::uint32_t crcA, std::uint32_t crcB, std::uint64_t lenB);

/// Bit-by-bit reference implementations, for tests only (slow).
std::uint16_t crc16CcittFalseBitwise(const std::uint8_t* data, std::size_t n);
std::uint32_t crc32IeeeBitwise(const std::uint8_t* data, std::size_t n);

}  // namespace starcal::link
