// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include "autonav/plan/grid_graph.h"

namespace autonav::plan {

// A grid's free nodes as bits, 64 to a word, so that a straight jump scans a word at a time.
// Row r holds grid row r - 1 (rows -1 and height are all blocked) and bit b holds column b - 1
// (columns -1 and width are blocked). Transposed, "rows" are the grid's columns, for vertical
// scans with the same code.
class BitRows {
 public:
  BitRows() = default;
  BitRows(const GridGraph& graph, bool transposed);

  int words() const { return words_; }
  const uint64_t* Row(int r) const { return &bits_[static_cast<size_t>(r) * words_]; }

  // The first bit after `b` in row r that is blocked, or free with a forced neighbour: a free bit
  // in the row above or below whose predecessor (in scan direction) is blocked. Sets *blocked
  // to whether the stop is a blocked bit. There is always one: the blocked end of the row.
  int ScanUp(int r, int b, bool* blocked) const;
  // The same, scanning towards bit 0.
  int ScanDown(int r, int b, bool* blocked) const;

 private:
  int words_ = 0;
  std::vector<uint64_t> bits_;
};

}  // namespace autonav::plan
