// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include "autonav/grid/map.h"

namespace autonav::analyze {

// A box of whole cells, half-open: columns [i0, i1) and rows [j0, j1), rows counted from the
// bottom as in grid::Map.
struct CellBox {
  int i0 = 0;
  int j0 = 0;
  int i1 = 0;
  int j1 = 0;

  int Width() const { return i1 - i0; }
  int Height() const { return j1 - j0; }
  long long Area() const { return static_cast<long long>(Width()) * Height(); }
  CellBox Union(const CellBox& o) const;
  friend bool operator==(const CellBox& a, const CellBox& b) = default;
  // Scan order of the lower-left corner, then the upper-right one: the order of every output.
  friend bool operator<(const CellBox& a, const CellBox& b);
};

// Which cells of a map count as blocked (occupied, and unknown when `unknown_blocks`), with a
// summed-area table so that the blocked cells of any box are counted in O(1).
class BlockedGrid {
 public:
  BlockedGrid(const grid::Map& map, bool unknown_blocks);
  // `blocked` is row-major from the bottom row, width * height entries, non-zero = blocked.
  BlockedGrid(int width, int height, std::vector<uint8_t> blocked);

  int width() const { return width_; }
  int height() const { return height_; }
  bool at(int i, int j) const { return blocked_[static_cast<size_t>(j) * width_ + i] != 0; }
  long long BlockedCount() const { return CountIn({0, 0, width_, height_}); }
  long long CountIn(const CellBox& box) const;
  long long FreeIn(const CellBox& box) const { return box.Area() - CountIn(box); }

 private:
  void BuildSums();
  long long Sum(int i, int j) const { return sums_[static_cast<size_t>(j) * (width_ + 1) + i]; }

  int width_ = 0;
  int height_ = 0;
  std::vector<uint8_t> blocked_;
  std::vector<long long> sums_;  // (width + 1) x (height + 1), sums_[j][i] = cells below-left
};

}  // namespace autonav::analyze
