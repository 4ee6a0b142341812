// SPDX-License-Identifier: GPL-3.0-or-later
#include "link/link_url.h"

#include <charconv>

#include "error.h"

namespace starcal::link {
namespace {

[[noreturn]] void fail(std::string_view text, const std::string& why) {
  throw InputError("link address '" + std::string(text) + "': " + why +
                   " (expected udp://HOST:PORT, tcp://HOST:PORT[?listen=1] or "
                   "serial:///dev/ttyUSB0?baud=921600)");
}

bool parseUint(std::string_view s, std::uint64_t max, std::uint64_t& out) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && out <= max;
}

}  // namespace

LinkUrl parseLinkUrl(std::string_view text) {
  LinkUrl u;
  const std::size_t sep = text.find("://");
  if (sep == std::string_view::npos) fail(text, "no scheme");
  const std::string_view scheme = text.substr(0, sep);
  std::string_view rest = text.substr(sep + 3);
  std::string_view query;
  if (const std::size_t q = rest.find('?'); q != std::string_view::npos) {
    query = rest.substr(q + 1);
    rest = rest.substr(0, q);
  }
  if (scheme == "udp" || scheme == "tcp") {
    u.scheme = scheme == "udp" ? LinkUrl::Scheme::Udp : LinkUrl::Scheme::Tcp;
    std::string_view host, port;
    if (!rest.empty() && rest.front() == '[') {
      const std::size_t close = rest.find(']');
      if (close == std::string_view::npos) fail(text, "unclosed '[' in the IPv6 address");
      host = rest.substr(1, close - 1);
      if (host.empty()) fail(text, "empty IPv6 address");
      const std::string_view after = rest.substr(close + 1);
      if (after.empty() || after.front() != ':') fail(text, "missing ':PORT'");
      port = after.substr(1);
    } else {
      const std::size_t colon = rest.rfind(':');
      if (colon == std::string_view::npos) fail(text, "missing ':PORT'");
      host = rest.substr(0, colon);
      if (host.find(':') != std::string_view::npos) fail(text, "IPv6 addresses go in brackets");
      port = rest.substr(colon + 1);
    }
    if (host.find('/') != std::string_view::npos) fail(text, "a path is not allowed");
    std::uint64_t p = 0;
    if (!parseUint(port, 65535, p)) fail(text, "port must be an integer 0..65535");
    u.host = host.empty() ? "127.0.0.1" : std::string(host);
    u.port = static_cast<std::uint16_t>(p);
  } else if (scheme == "serial") {
    u.scheme = LinkUrl::Scheme::Serial;
    if (rest.empty()) fail(text, "no serial device");
    u.device = std::string(rest);
  } else {
    fail(text, "unknown scheme '" + std::string(scheme) + "'");
  }

  while (!query.empty()) {
    const std::size_t amp = query.find('&');
    const std::string_view item = query.substr(0, amp);
    query = amp == std::string_view::npos ? std::string_view() : query.substr(amp + 1);
    const std::size_t eq = item.find('=');
    const std::string_view key = item.substr(0, eq);
    const std::string_view val = eq == std::string_view::npos ? std::string_view() : item.substr(eq + 1);
    std::uint64_t n = 0;
    const bool serial = u.scheme == LinkUrl::Scheme::Serial;
    if (key == "listen" && u.scheme == LinkUrl::Scheme::Tcp) {
      if (val == "1" || val == "true" || eq == std::string_view::npos)
        u.listen = true;
      else if (val == "0" || val == "false")
        u.listen = false;
      else
        fail(text, "listen must be 1 or 0");
    } else if (key == "baud" && serial) {
      if (!parseUint(val, 100'000'000, n) || n == 0) fail(text, "baud must be a positive integer");
      u.baud = static_cast<std::uint32_t>(n);
    } else if (key == "data" && serial) {
      if (!parseUint(val, 8, n) || n < 5) fail(text, "data must be 5..8");
      u.data_bits = static_cast<int>(n);
    } else if (key == "stop" && serial) {
      if (val != "1" && val != "2") fail(text, "stop must be 1 or 2");
      u.stop_bits = val == "1" ? 1 : 2;
    } else if (key == "parity" && serial) {
      if (val == "none")
        u.parity = 'N';
      else if (val == "even")
        u.parity = 'E';
      else if (val == "odd")
        u.parity = 'O';
      else
        fail(text, "parity must be none, even or odd");
    } else if (key == "flow" && serial) {
      if (val == "none")
        u.rts_cts = false;
      else if (val == "rtscts")
        u.rts_cts = true;
      else
        fail(text, "flow must be none or rtscts");
    } else {
      fail(text, "unknown option '" + std::string(key) + "'");
    }
  }
  return u;
}

std::string LinkUrl::toString() const {
  if (scheme == Scheme::Serial) {
    std::string s = "serial://" + device + "?baud=" + std::to_string(baud);
    if (data_bits != 8) s += "&data=" + std::to_string(data_bits);
    if (parity != 'N') s += parity == 'E' ? "&parity=even" : "&parity=odd";
    if (stop_bits != 1) s += "&stop=2";
    if (rts_cts) s += "&flow=rtscts";
    return s;
  }
  const bool v6 = host.find(':') != std::string::npos;
  std::string s = std::string(scheme == Scheme::Udp ? "udp://" : "tcp://") + (v6 ? "[" + host + "]" : host) + ":" +
                  std::to_string(port);
  if (listen) s += "?listen=1";
  return s;
}

}  // namespace starcal::link
