// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "autonav/core/geometry.h"

namespace autonav::io {

// One line of a pairs file of bench/ (bench/pairs-*.txt): a named start and goal on a map.
struct PairsQuery {
  std::string name;
  std::string map;   // as written
  core::Vec2 start;  // world metres
  core::Vec2 goal;
  double steps = 1;     // lra-faces' smallest M: a whole number >= 1 (an-bench does not use it)
  double max_step = 0;  // smt's move limit, > 0
  double inflate = 0;   // robot radius the query is meant for, >= 0
  int line = 0;         // line number in the file, for messages
};

// Reads a pairs file (`name map start goal steps max_step inflate` per line, '#' comments,
// blank lines skipped). A file without queries and every malformed line are core::InputErrors
// naming the source (and line).
std::vector<PairsQuery> ReadPairs(std::istream& in, const std::string& source);
std::vector<PairsQuery> ReadPairsFile(const std::string& path);

}  // namespace autonav::io
