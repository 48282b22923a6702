// SPDX-License-Identifier: MIT
#include "autonav/grid/map.h"

#include <cmath>

#include "autonav/core/saturate.h"

namespace autonav::grid {

Map::Map(int width, int height, double resolution, core::Vec2 origin, Cell fill)
    : width_(width),
      height_(height),
      resolution_(resolution),
      origin_(origin),
      cells_(static_cast<size_t>(width) * height, fill) {}

// Saturated: a point a billion cells off the map (a huge robot radius, a far window) must stay
// off it, not wrap into it as an int overflow did.
void Map::WorldToCell(core::Vec2 p, int* i, int* j) const {
  *i = core::FloorToInt((p.x - origin_.x) / resolution_);
  *j = core::FloorToInt((p.y - origin_.y) / resolution_);
}

bool OccupiedAt(const Map& map, core::Vec2 p) {
  int i, j;
  map.WorldToCell(p, &i, &j);
  return map.InBounds(i, j) && map.at(i, j) == Cell::kOccupied;
}

bool SegmentTouchesOccupied(const Map& map, core::Vec2 a, core::Vec2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const int steps = 1 + core::CeilToInt(2 * std::hypot(dx, dy) / map.resolution());
  for (int s = 0; s <= steps; ++s) {
    const double f = static_cast<double>(s) / steps;
    if (OccupiedAt(map, {a.x + f * dx, a.y + f * dy})) return true;
  }
  return false;
}

}  // namespace autonav::grid
