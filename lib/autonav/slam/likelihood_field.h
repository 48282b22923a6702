// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>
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
//
// A coarse level (cells `coarse_factor` times larger, the field of its occupied cells with a sigma
// of one coarse cell) serves the first, wide pass of a coarse-to-fine search.
class LikelihoodField {
 public:
  explicit LikelihoodField(double sigma, int coarse_factor = 4);

  // Brings the field up to date with `grid` after an insertion whose echoes were `hits` (in the
  // grid's frame): the cells they turned occupied are stamped; a grid that grew is redone whole.
  void Update(const ProbabilityGrid& grid, const std::vector<core::Vec2>& hits);

  double resolution() const { return fine_.resolution; }
  double coarse_resolution() const { return coarse_.resolution; }
  int coarse_factor() const { return coarse_factor_; }
  // The cell holding p at either level.
  void CellOf(core::Vec2 p, int* i, int* j) const { fine_.CellOf(p, i, j); }
  void CoarseCellOf(core::Vec2 p, int* i, int* j) const { coarse_.CellOf(p, i, j); }
  // 0..255 at cell (i, j) of the grid it follows, or of the coarse level; 0 outside.
  uint8_t Value(int i, int j) const { return fine_.Value(i, j); }
  uint8_t CoarseValue(int i, int j) const { return coarse_.Value(i, j); }

 private:
  struct Level {
    double resolution = 0;
    core::Vec2 origin;
    int width = 0, height = 0;
    int radius = 0;               // cells the kernel reaches
    std::vector<uint8_t> kernel;  // (2 radius + 1)² values
    std::vector<uint8_t> values;

    void Reset(double res, core::Vec2 corner, int w, int h, double sigma);
    void Stamp(int i, int j);
    void CellOf(core::Vec2 p, int* i, int* j) const {
      *i = static_cast<int>(std::floor((p.x - origin.x) / resolution));
      *j = static_cast<int>(std::floor((p.y - origin.y) / resolution));
    }
    uint8_t Value(int i, int j) const {
      return i >= 0 && j >= 0 && i < width && j < height
                 ? values[static_cast<size_t>(j) * width + i]
                 : uint8_t{0};
    }
  };
  void Rebuild(const ProbabilityGrid& grid);
  void StampOccupied(int i, int j);

  double sigma_;
  int coarse_factor_;
  Level fine_, coarse_;
};

}  // namespace autonav::slam
