// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file acutrol_codec.h
/// The ACUTROL-style command language (docs/table.md): the driver's codec (requests to command
/// lines, reply lines to meanings) and the parser of command lines that the simulated table
/// (simdevice/sim_table.h) runs on, so both sides read one grammar.
///
/// Commands as open drivers use them: `:mode 1,pos|rate`, `:mode:off 1`, `:mode? 1`,
/// `:dem:pos 1,x`, `:dem:delta 1,x`, `:dem:rate 1,x`, `:read:pos? 1;rate? 1`, `:limit:absolute? 1`,
/// `:lim:rate pos,1,x`, `:lim:acc pos,1,x`, `:interlock? 1`, `:int:close 1`, `:int:open 1`,
/// `:int:reset 1`, `:utility:lockout on|off`, `*idn?`, `*stb?`. Units: deg, deg/s, deg/s^2.
/// Several commands go on one line, separated by ';'; a command without a leading ':' after a
/// ';' continues the path of the one before (`:read:pos? 1;rate? 1` reads position and rate).
/// Every node may be abbreviated to any prefix of its name (`:D:P 1,90`, `:demand:position 1,90`).
/// Every line gets one reply line: the answers of its queries joined by ';', "OK" when it has
/// none, or `ERR <code>,"<text>"` when a command of it is refused (the commands before it in the
/// line were carried out, those after it were not).
#include <optional>
#include <string>
#include <vector>

#include "table/table.h"

namespace starcal::table {

class AcutrolCodec : public TableCodec {
 public:
  std::string name() const override { return "acutrol"; }
  std::string encode(const TableRequest& r) const override;
  TableReply decode(const TableRequest& r, const std::string& line) const override;
};

/// One command of a line, as the controller reads it.
struct AcutrolCommand {
  /// The header's nodes by their full names ("demand", "position"; "*idn" for a common command).
  std::vector<std::string> path;
  bool query = false;             ///< the header ended in '?' (or is a read)
  std::vector<std::string> args;  ///< comma-separated arguments, trimmed
  std::string text;               ///< the command as written (for messages)
};

/// A command line the controller could not read: the SCPI-style code and why.
struct AcutrolParseError {
  int code = -100;
  std::string text;
};

/// Splits and reads a command line (terminator removed). Each element is a command or the
/// reason it cannot be read; reading stops at the first bad one (a controller carries out the
/// commands before it and none after).
struct AcutrolLine {
  std::vector<AcutrolCommand> commands;
  std::optional<AcutrolParseError> error;  ///< set: commands holds the ones before it
};
AcutrolLine parseAcutrolLine(const std::string& line);

/// "ERR <code>,\"<text>\"" (quotes in text replaced).
std::string acutrolError(int code, const std::string& text);

/// A number as the codec writes it (%.10g, never "nan" or "inf").
std::string acutrolNumber(double v);

}  // namespace starcal::table
