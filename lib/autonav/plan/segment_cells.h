// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

namespace autonav::plan {

// Calls fn(i, j) for every unit cell [i, i+1) x [j, j+1) that the closed segment a-b (in cell
// units) touches or passes within `eps` of, column by column. `eps` > 0 makes the walk
// conservative against rounding: a segment through a lattice corner visits all four cells there.
// Stops and returns false as soon as fn returns false.
template <class Fn>
bool ForEachCellOnSegment(double ax, double ay, double bx, double by, double eps, Fn&& fn) {
  if (ax > bx) {
    std::swap(ax, bx);
    std::swap(ay, by);
  }
  const int i0 = static_cast<int>(std::floor(ax - eps));
  const int i1 = static_cast<int>(std::floor(bx + eps));
  const double dx = bx - ax;
  auto y_at = [&](double x) {
    if (dx <= 0) return ay;
    return ay + (by - ay) * ((std::clamp(x, ax, bx) - ax) / dx);
  };
  for (int i = i0; i <= i1; ++i) {
    double ylo, yhi;
    if (dx <= 0) {
      ylo = std::min(ay, by);
      yhi = std::max(ay, by);
    } else {
      double y0 = y_at(i - eps), y1 = y_at(i + 1 + eps);
      ylo = std::min(y0, y1);
      yhi = std::max(y0, y1);
    }
    const int j0 = static_cast<int>(std::floor(ylo - eps));
    const int j1 = static_cast<int>(std::floor(yhi + eps));
    for (int j = j0; j <= j1; ++j) {
      if (!fn(i, j)) return false;
    }
  }
  return true;
}

}  // namespace autonav::plan
