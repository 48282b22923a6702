// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "autonav/core/format.h"

namespace autonav::app {

// Value checks for numeric options with plain messages: "--inflate: must be a number >= 0, got
// '-1'". CLI::NonNegativeNumber and CLI::PositiveNumber say "Value -1 not in range 0.000000 to"
// and then the largest double written out in full, 309 digits.
inline CLI::Validator AtLeast(double min) {
  return CLI::Validator(
      [min](std::string& text) {
        double v;
        if (core::ParseDouble(text, &v) && v >= min) return std::string();
        return "must be a number >= " + core::FormatFixed(min) + ", got '" + text + "'";
      },
      ">= " + core::FormatFixed(min));
}

inline CLI::Validator Above(double min) {
  return CLI::Validator(
      [min](std::string& text) {
        double v;
        if (core::ParseDouble(text, &v) && v > min) return std::string();
        return "must be a number > " + core::FormatFixed(min) + ", got '" + text + "'";
      },
      "> " + core::FormatFixed(min));
}

}  // namespace autonav::app
