// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace autonav::io {

// One `flag: value` line of a parameter file; a list value is joined with commas.
struct ParamEntry {
  std::string key;
  std::string value;
  int line = 0;
};

// Reads a YAML parameter file of `flag: value` (or `flag: [a, b]`) lines, in file order.
// Errors name `source` (the file) and the line.
std::vector<ParamEntry> ReadParams(std::istream& in, const std::string& source);
std::vector<ParamEntry> ReadParamFile(const std::string& path);

}  // namespace autonav::io
