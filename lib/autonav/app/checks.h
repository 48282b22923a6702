// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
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

// The range every FLOAT option's value must lie in, whatever the option: no metric, weight or
// duration of a navigation tool is beyond a billion or, unless zero, below a billionth, and
// values there (1e300, 1e-300, inf, nan) overflowed into cell counts, loops that never end and
// inf in the outputs. An option's own check narrows this further; Tool::Run applies it to every
// FLOAT option given (and the tools that read option values from a file, to those).
inline constexpr double kLargestOptionValue = 1e9;
inline constexpr double kSmallestOptionValue = 1e-9;

// "" when every comma-separated number of `text` is in the common range, else the message.
inline std::string CommonRangeError(const std::string& name, const std::string& text) {
  size_t from = 0;
  for (;;) {
    const size_t comma = text.find(',', from);
    const std::string item = text.substr(from, comma == std::string::npos ? comma : comma - from);
    double v;
    const double a = core::ParseDouble(item, &v) ? std::abs(v) : -1;
    if (!(a == 0 || (a >= kSmallestOptionValue && a <= kLargestOptionValue)))
      return name + ": must be 0 or between 1e-9 and 1e9 in magnitude, got '" + item + "'";
    if (comma == std::string::npos) return "";
    from = comma + 1;
  }
}

// A time limit: seconds >= 0, 0 or inf for none (NaN is refused). Any positive value works: the
// solver layer turns it into a deadline with saturation (smt::Deadline).
inline CLI::Validator TimeLimit() {
  return CLI::Validator(
      [](std::string& text) {
        double v = 0;
        if ((core::ParseDouble(text, &v) && v >= 0) || text == "inf") return std::string();
        return "must be a number of seconds >= 0, or inf, got '" + text + "'";
      },
      "SECONDS >= 0 or inf");
}

// A number in [lo, hi]. CLI::Range lets NaN through (every comparison with it is false): an-slam
// --resolution nan then never ended.
inline CLI::Validator Within(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) {
        double v;
        if (core::ParseDouble(text, &v) && v >= lo && v <= hi) return std::string();
        return "must be a number in [" + core::FormatFixed(lo) + ", " + core::FormatFixed(hi) +
               "], got '" + text + "'";
      },
      "in [" + core::FormatFixed(lo) + ", " + core::FormatFixed(hi) + "]");
}

}  // namespace autonav::app
