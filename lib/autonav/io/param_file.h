// SPDX-License-Identifier: MIT
#pragma once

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
// Errors name the file and line.
std::vector<ParamEntry> ReadParamFile(const std::string& path);

}  // namespace autonav::io
