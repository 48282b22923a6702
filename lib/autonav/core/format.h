// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace autonav::core {

// The one float format of every text artifact: fixed notation with `decimals` digits after the
// point, trailing zeros and a trailing point dropped, and "-0" printed as "0". Deterministic and
// exact to the printed digits, so a value read back and printed again gives the same text.
std::string FormatFixed(double value, int decimals = 6);

// `text` with every control byte (newline, CR, NUL, DEL...) written as \xNN: what goes into a
// comment of a text artifact must stay on its line (a file name with a newline in it would
// otherwise start a command of a formula or a row of a CSV).
std::string EscapeControl(const std::string& text);

// Parses a whole string as a finite double; false on trailing junk, empty text, inf or nan.
bool ParseDouble(const std::string& text, double* value);

// Parses "X,Y" (or "X,Y,..." with exactly `count` numbers) into `out`; false when malformed.
bool ParseNumberList(const std::string& text, int count, double* out);

}  // namespace autonav::core
