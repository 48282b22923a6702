// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include "autonav/core/geometry.h"
#include "autonav/slam/probability_grid.h"

namespace autonav::slam {

// How likely an echo is at each cell of a submap: exp(-d² / 2σ²), d the distance to the nearest
// cell the submap holds occupied (probability above one half), in 0..255. The local scan matcher
// scores a pose by the mean of this field under the scan's echoes. A probability grid built from
// a few sparse scans scores a pose by whether each echo lands on the very cell an earlier echo
// hit: the score is a comb of spikes in which the exhaustive search may pick a wrong rotation
// (measured on the Radish logs with the scans inserted at their reference poses: heading errors
// of 4-12° in 1-3 % of the scans, none above 1.8° with the field). The field has the grid's cells
// and grows with it; cells are only ever raised (a wall that a later scan clears stays in the
// field until the grid grows, a submap lives for a few dozen scans).
class LikelihoodField {
 public:
  explicit LikelihoodField(double sigma);

  // Brings the field up to date with `grid` after an insertion whose echoes were `hits` (in the
  // grid's frame): the cells they turned occupied are stamped; a grid that grew is redone whole.
  void Update(const ProbabilityGrid& grid, const std::vector<core::Vec2>& hits);

  // 0..255 at cell (i, j) of the grid it follows; 0 outside.
  uint8_t Value(int i, int j) const {
    return i >= 0 && j >= 0 && i < width_ && j < height_
               ? values_[static_cast<size_t>(j) * width_ + i]
               : uint8_t{0};
  }

 private:
  void Stamp(int i, int j);
  void Rebuild(const ProbabilityGrid& grid);

  double sigma_;
  int radius_ = 0;               // cells the kernel reaches
  std::vector<uint8_t> kernel_;  // (2 radius + 1)² values
  double resolution_ = 0;
  core::Vec2 origin_;
  int width_ = 0, height_ = 0;
  std::vector<uint8_t> values_;
};

}  // namespace autonav::slam
