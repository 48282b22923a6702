// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "autonav/core/geometry.h"
#include "autonav/grid/map.h"

namespace autonav::localize {

// The exact Euclidean distance from every cell centre to the nearest occupied cell centre, capped
// at `cap` metres (unknown cells are not obstacles). Computed by the separable squared-distance
// transform of Felzenszwalb and Huttenlocher (a lower envelope of parabolas per column, then per
// row), O(cells). This is the distance amcl's likelihood field uses; plan::Clearance measures to
// cell squares instead, which would put every beam end inside a wall cell at distance 0.
class DistanceField {
 public:
  DistanceField(const grid::Map& map, double cap);

  int width() const { return width_; }
  int height() const { return height_; }
  double cap() const { return cap_; }
  bool has_obstacles() const { return has_obstacles_; }
  // Metres from the centre of cell (i, j), which must be in the map.
  float At(int i, int j) const { return dist_[static_cast<size_t>(j) * width_ + i]; }
  const std::vector<float>& values() const { return dist_; }

 private:
  int width_;
  int height_;
  double cap_;
  bool has_obstacles_ = false;
  std::vector<float> dist_;
};

// The squared distance transform of one row of samples f (0 at obstacles, a large value
// elsewhere): d[q] = min over p of (q - p)^2 + f[p]. `v` and `z` are scratch of n and n + 1.
void SquaredDistance1d(const double* f, int n, double* d, int* v, double* z);

}  // namespace autonav::localize
