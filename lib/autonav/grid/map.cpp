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

}  // namespace autonav::grid
