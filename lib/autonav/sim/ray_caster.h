// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "autonav/core/geometry.h"
#include "autonav/grid/map.h"

namespace autonav::sim {

// Exact ray casting on an occupancy grid. A ray walks the cells it crosses in order (the DDA of
// Amanatides and Woo); the range is the distance to the point where it enters the square of the
// first blocked cell, so it is exact to rounding, not to the cell. Blocked means occupied, or
// unknown when `unknown_blocks` (a simulated world's unknown cells stand for unmapped matter).
// Cells outside the map are free. The map must outlive the caster.
class RayCaster {
 public:
  explicit RayCaster(const grid::Map& map, bool unknown_blocks = true);

  const grid::Map& map() const { return map_; }
  bool Blocked(int i, int j) const {
    return map_.InBounds(i, j) && blocked_[static_cast<size_t>(j) * map_.width() + i] != 0;
  }

  // The distance from `origin` along heading `angle` to the first blocked square, or `max_range`
  // when there is none within it (0 when the origin lies in a blocked cell). `visit(i, j)` sees
  // every in-map cell the ray crosses before that, the origin's first; `hit_i`, `hit_j` get the
  // blocked cell (or -1 when none was hit).
  template <typename Visit>
  double Cast(core::Vec2 origin, double angle, double max_range, Visit&& visit,
              int* hit_i = nullptr, int* hit_j = nullptr) const;
  double Cast(core::Vec2 origin, double angle, double max_range) const {
    return Cast(origin, angle, max_range, [](int, int) {});
  }

 private:
  const grid::Map& map_;
  std::vector<uint8_t> blocked_;
};

template <typename Visit>
double RayCaster::Cast(core::Vec2 origin, double angle, double max_range, Visit&& visit, int* hit_i,
                       int* hit_j) const {
  if (hit_i) *hit_i = -1;
  if (hit_j) *hit_j = -1;
  const double res = map_.resolution();
  // Cell units: cell (i, j) is the square [i, i + 1] x [j, j + 1].
  const double ox = (origin.x - map_.origin().x) / res, oy = (origin.y - map_.origin().y) / res;
  const double dx = std::cos(angle), dy = std::sin(angle);
  const double t_end = max_range / res;
  int i = static_cast<int>(std::floor(ox)), j = static_cast<int>(std::floor(oy));
  const int si = dx > 0 ? 1 : -1, sj = dy > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Each crossing time is computed from the boundary itself, not accumulated, so it stays exact.
  auto next_x = [&] { return dx != 0 ? ((dx > 0 ? i + 1 : i) - ox) / dx : kInf; };
  auto next_y = [&] { return dy != 0 ? ((dy > 0 ? j + 1 : j) - oy) / dy : kInf; };
  double tx = next_x(), ty = next_y();
  auto blocked_here = [&] {
    if (!Blocked(i, j)) return false;
    if (hit_i) *hit_i = i;
    if (hit_j) *hit_j = j;
    return true;
  };
  if (blocked_here()) return 0;
  while (true) {
    if (map_.InBounds(i, j)) visit(i, j);
    double t = std::min(tx, ty);
    if (t > t_end) return max_range;
    if (tx <= ty) {
      i += si;
      tx = next_x();
    } else {
      j += sj;
      ty = next_y();
    }
    if (blocked_here()) return t * res;
  }
}

}  // namespace autonav::sim
