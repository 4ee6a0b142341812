// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file error.h
/// Errors the core reports. The core never prints or exits: it throws InputError for bad
/// input (the message names the file, line or field and what was expected) and returns
/// diagnostics otherwise. The app maps InputError to exit code 3.
#include <stdexcept>
#include <string>

namespace starcal {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace starcal
