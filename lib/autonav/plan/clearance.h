// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "autonav/core/geometry.h"
#include "autonav/grid/map.h"

namespace autonav::plan {

// The exact Euclidean distance from every cell centre of a map to the nearest blocked cell
// *square* (not centre), computed up to `cap` metres: a row pass finds the nearest blocked column
// in each row, a column pass takes the minimum over the rows within the cap. O(cells * cap/res).
// Blocked means occupied, or unknown when `unknown_blocks`. Beside the transform it answers the
// exact questions the planners need with the same rule as an-check: a point or segment is clear
// for a disc of radius r when its distance to every blocked square is >= r (and > 0 when r = 0).
// A segment test walks the cells it touches, settles most by their centre distance and tests
// the rows near the others exactly: a square's distance to a segment is convex in the square's
// column, so in each row only the nearest blocked cells on either side of the segment's closest
// columns can collide (found in O(1) from per-row nearest-blocked tables).
// The map must outlive this object.
class Clearance {
 public:
  Clearance(const grid::Map& map, bool unknown_blocks, double cap);
  Clearance(const Clearance&) = delete;
  Clearance& operator=(const Clearance&) = delete;

  const grid::Map& map() const { return map_; }
  double cap() const { return cap_; }
  bool Blocked(int i, int j) const { return blocked_[Index(i, j)] != 0; }
  // Distance in metres from the centre of cell (i, j) to the nearest blocked square, or cap()
  // when that is farther than the cap. 0 for a blocked cell.
  double At(int i, int j) const;
  // Whether a disc of radius r centred on cell (i, j)'s centre is clear (the inflated grid).
  bool CentreClear(int i, int j, double r) const;

  // Exact tests for a disc of radius r at a point / swept along a-b.
  bool PointClear(core::Vec2 p, double r) const;
  bool SegmentClear(core::Vec2 a, core::Vec2 b, double r) const;
  // The blocked cell nearest to p within r + one cell, for messages: "the occupied cell at
  // (x, y)" or "the unknown cell at (x, y)".
  std::string DescribeNearestBlocked(core::Vec2 p, double r) const;

 private:
  size_t Index(int i, int j) const { return static_cast<size_t>(j) * map_.width() + i; }
  void Compute();
  // The exact test of a-b against the blocked cells of rows first..last.
  bool RowsClear(core::Vec2 a, core::Vec2 b, double r, int first, int last) const;

  const grid::Map& map_;
  double cap_;
  int cap_cells_;
  std::vector<uint8_t> blocked_;
  std::vector<float> dist2_;         // squared distance in cell units, capped
  static constexpr int kBlock = 16;  // cells per side of a block in block_min2_
  int blocks_x_ = 0, blocks_y_ = 0;
  std::vector<float> block_min2_;  // per block: the least dist2_ of its cells (0 if one is blocked)
  std::vector<int> left_;          // per cell: the nearest blocked column at or left of it, or -1
  std::vector<int> right_;         // at or right of it, or width
};

}  // namespace autonav::plan
