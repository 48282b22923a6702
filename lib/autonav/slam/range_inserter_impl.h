// SPDX-License-Identifier: MIT
// The template part of range_inserter.h.
#pragma once

#include <cmath>
#include <limits>

namespace autonav::slam {

template <typename Visit>
void TraceCells(const ProbabilityGrid& grid, core::Vec2 a, core::Vec2 b, Visit&& visit) {
  const double res = grid.resolution();
  const double ax = (a.x - grid.origin().x) / res, ay = (a.y - grid.origin().y) / res;
  const double bx = (b.x - grid.origin().x) / res, by = (b.y - grid.origin().y) / res;
  int i = static_cast<int>(std::floor(ax)), j = static_cast<int>(std::floor(ay));
  const int bi = static_cast<int>(std::floor(bx)), bj = static_cast<int>(std::floor(by));
  const double dx = bx - ax, dy = by - ay;
  const int step_i = dx > 0 ? 1 : -1, step_j = dy > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Parameter t in [0, 1] along the segment at which the next vertical / horizontal cell edge is.
  double t_max_i = dx != 0 ? ((dx > 0 ? i + 1 - ax : ax - i) / std::abs(dx)) : kInf;
  double t_max_j = dy != 0 ? ((dy > 0 ? j + 1 - ay : ay - j) / std::abs(dy)) : kInf;
  const double t_delta_i = dx != 0 ? 1 / std::abs(dx) : kInf;
  const double t_delta_j = dy != 0 ? 1 / std::abs(dy) : kInf;
  const int max_steps = std::abs(bi - i) + std::abs(bj - j);
  for (int n = 0; n < max_steps && !(i == bi && j == bj); ++n) {
    visit(i, j);
    if (t_max_i < t_max_j) {
      i += step_i;
      t_max_i += t_delta_i;
    } else {
      j += step_j;
      t_max_j += t_delta_j;
    }
  }
}

}  // namespace autonav::slam
