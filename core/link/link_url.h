// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file link_url.h
/// The live-link address syntax of docs/protocol.md, section "Link addresses":
///   udp://HOST:PORT                      receive datagrams on HOST:PORT (senders: destination)
///   tcp://HOST:PORT                      connect to a device that serves on HOST:PORT
///   tcp://HOST:PORT?listen=1             accept one device connection on HOST:PORT
///   serial:///dev/ttyUSB0?baud=921600    serial port, 8N1 unless data/parity/stop say otherwise
/// An empty HOST means 127.0.0.1: listeners bind to localhost unless an address such as
/// 0.0.0.0 or [::] is given explicitly. IPv6 literals go in brackets.
#include <cstdint>
#include <string>
#include <string_view>

namespace starcal::link {

struct LinkUrl {
  enum class Scheme { Udp, Tcp, Serial };
  Scheme scheme = Scheme::Udp;
  // udp / tcp
  std::string host = "127.0.0.1";  ///< without brackets for IPv6
  std::uint16_t port = 0;          ///< 0 = any free port (listeners only)
  bool listen = false;             ///< tcp: accept instead of connect (udp always binds)
  // serial
  std::string device;  ///< e.g. /dev/ttyUSB0 or COM3
  std::uint32_t baud = 921600;
  int data_bits = 8;     ///< 5..8
  char parity = 'N';     ///< 'N', 'E' or 'O'
  int stop_bits = 1;     ///< 1 or 2
  bool rts_cts = false;  ///< hardware flow control

  /// Canonical text form; parseLinkUrl(u.toString()) == u.
  std::string toString() const;
  bool operator==(const LinkUrl&) const = default;
};

/// Parses a link address. Throws InputError naming the address and what was expected.
LinkUrl parseLinkUrl(std::string_view text);

}  // namespace starcal::link
