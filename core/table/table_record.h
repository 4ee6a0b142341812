// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file table_record.h
/// The table's stream in a recording (RecordKind::Table, docs/live.md section 4 and
/// docs/table.md): readings, the command lines sent and the executor's events, each a record of
/// its own in the order they happened among the device's chunks, so a replay gives the same
/// executed-step checks, messages and stop cause bit for bit.
///
/// Payload (little-endian): u8 type, u8 version (1), then
///   type 1 reading: u8 axes N (1..16), u8 status byte, N x (f64 position rad, f64 rate rad/s,
///                   u8 interlock 0 closed | 1 open | 2 fault | 255 unknown); host time = rx_ns
///   type 2 command: the command line as sent (UTF-8, no terminator)
///   type 3 event:   one JSON object {"event": ..., ...} (plan_executor.h)
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "table/table.h"

namespace starcal::table {

enum class TableRecordType : std::uint8_t { Reading = 1, Command = 2, Event = 3 };

std::vector<std::uint8_t> encodeReading(const TableReading& r);
std::vector<std::uint8_t> encodeCommand(const std::string& line);
std::vector<std::uint8_t> encodeEvent(const nlohmann::json& e);

struct TableRecord {
  TableRecordType type = TableRecordType::Reading;
  TableReading reading;  ///< type 1 (host_ns = the record's rx_ns)
  std::string text;      ///< type 2
  nlohmann::json event;  ///< type 3
};

/// Reads a payload; false with the reason when it is not one (the record is then skipped and
/// counted, never trusted).
bool decodeTableRecord(const std::uint8_t* p, std::size_t n, std::int64_t rx_ns, TableRecord& out, std::string& why);

}  // namespace starcal::table
