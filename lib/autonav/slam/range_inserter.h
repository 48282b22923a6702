// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "autonav/slam/probability_grid.h"
#include "autonav/slam/range_data.h"

namespace autonav::slam {

// Inserts scans into a probability grid with the inverse sensor model of Cartographer: the cell of
// each echo has its odds multiplied by hit/(1-hit); every other cell a beam crosses (up to its
// echo, or along a miss) by miss/(1-miss). Each cell changes at most once per scan, hits first.
//
// `miss_margin` (m) stops the misses of a beam with an echo that far short of it. A wall crosses
// the cells it lies in at random; a beam from elsewhere that passes through such a cell just in
// front of the wall marks it free, so that only cells lying mostly behind the surface stay
// occupied. It sharpens walls a little on exact simulated scans but shortens the trajectory on
// real logs (their walls are rough), and gains nothing on average there; an-slam leaves it at 0.
class RangeInserter {
 public:
  RangeInserter(double hit_probability, double miss_probability, double miss_margin = 0);

  // `data` must be in the grid's frame. The grid grows to hold it.
  void Insert(const RangeData& data, ProbabilityGrid* grid) const;

  double hit_probability() const { return hit_probability_; }
  double miss_probability() const { return miss_probability_; }

 private:
  double hit_probability_;
  double miss_probability_;
  double miss_margin_;
  std::vector<uint16_t> hit_table_;
  std::vector<uint16_t> miss_table_;
};

// Calls visit(i, j) for every cell the segment a→b passes through, in order from a's cell,
// b's cell excluded (Amanatides and Woo's traversal, exact for any direction).
template <typename Visit>
void TraceCells(const ProbabilityGrid& grid, core::Vec2 a, core::Vec2 b, Visit&& visit);

}  // namespace autonav::slam

#include "autonav/slam/range_inserter_impl.h"
