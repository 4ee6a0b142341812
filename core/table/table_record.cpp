// SPDX-License-Identifier: GPL-3.0-or-later
#include "table/table_record.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace starcal::table {

namespace {
constexpr std::uint8_t kVersion = 1;

void putF64(std::vector<std::uint8_t>& b, double v) {
  std::uint64_t u = 0;
  std::memcpy(&u, &v, 8);
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
}
double getF64(const std::uint8_t* p) {
  std::uint64_t u = 0;
  for (int i = 0; i < 8; ++i) u |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  double v = 0;
  std::memcpy(&v, &u, 8);
  return v;
}
}  // namespace

std::vector<std::uint8_t> encodeReading(const TableReading& r) {
  std::vector<std::uint8_t> b = {static_cast<std::uint8_t>(TableRecordType::Reading), kVersion,
                                 static_cast<std::uint8_t>(std::min<std::size_t>(r.axes.size(), 16)), r.status};
  for (std::size_t i = 0; i < r.axes.size() && i < 16; ++i) {
    putF64(b, r.axes[i].position);
    putF64(b, r.axes[i].rate);
    b.push_back(static_cast<std::uint8_t>(r.axes[i].interlock));
  }
  return b;
}

std::vector<std::uint8_t> encodeCommand(const std::string& line) {
  std::vector<std::uint8_t> b = {static_cast<std::uint8_t>(TableRecordType::Command), kVersion};
  b.insert(b.end(), line.begin(), line.end());
  return b;
}

std::vector<std::uint8_t> encodeEvent(const nlohmann::json& e) {
  std::vector<std::uint8_t> b = {static_cast<std::uint8_t>(TableRecordType::Event), kVersion};
  const std::string s = e.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  b.insert(b.end(), s.begin(), s.end());
  return b;
}

bool decodeTableRecord(const std::uint8_t* p, std::size_t n, std::int64_t rx_ns, TableRecord& out, std::string& why) {
  if (n < 2) {
    why = "table record shorter than its 2-byte head";
    return false;
  }
  if (p[1] != kVersion) {
    why = "table record version " + std::to_string(p[1]) + ", expected 1";
    return false;
  }
  switch (p[0]) {
    case 1: {
      if (n < 4 || p[2] < 1 || p[2] > 16 || n != 4 + 17u * p[2]) {
        why = "table reading of the wrong length";
        return false;
      }
      TableReading r;
      r.host_ns = rx_ns;
      r.status = p[3];
      r.fault = (r.status & 1u) != 0;
      r.remote = (r.status & 4u) != 0;
      for (std::size_t i = 0; i < p[2]; ++i) {
        const std::uint8_t* q = p + 4 + 17 * i;
        AxisReading a;
        a.position = getF64(q);
        a.rate = getF64(q + 8);
        const std::uint8_t il = q[16];
        a.interlock = il <= 2 ? static_cast<Interlock>(il) : Interlock::Unknown;
        if (!std::isfinite(a.position) || !std::isfinite(a.rate) || std::abs(a.position) > 1e7 ||
            std::abs(a.rate) > 1e5) {
          why = "table reading with a value that is not finite or out of range";
          return false;
        }
        r.axes.push_back(a);
      }
      out.type = TableRecordType::Reading;
      out.reading = std::move(r);
      return true;
    }
    case 2:
      out.type = TableRecordType::Command;
      out.text.assign(reinterpret_cast<const char*>(p + 2), n - 2);
      return true;
    case 3: {
      out.type = TableRecordType::Event;
      out.event = nlohmann::json::parse(p + 2, p + n, nullptr, false);
      if (out.event.is_discarded() || !out.event.is_object() || !out.event.contains("event") ||
          !out.event["event"].is_string()) {
        why = "table event that is not a JSON object with an \"event\" name";
        return false;
      }
      return true;
    }
    default: why = "unknown table record type " + std::to_string(p[0]); return false;
  }
}

}  // namespace starcal::table
