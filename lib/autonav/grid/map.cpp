// SPDX-License-Identifier: MIT
#include "autonav/grid/map.h"

#include <cmath>

namespace autonav::grid {

Map::Map(int width, int height, double resolution, core::Vec2 origin, Cell fill)
    : width_(width),
      height_(height),
      resolution_(resolution),
      origin_(origin),
      cells_(static_cast<size_t>(width) * height, fill) {}

void Map::WorldToCell(core::Vec2 p, int* i, int* j) const {
  *i = static_cast<int>(std::floor((p.x - origin_.x) / resolution_));
  *j = static_cast<int>(std::floor((p.y - origin_.y) / resolution_));
}

}  // namespace autonav::grid
