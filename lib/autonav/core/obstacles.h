// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "autonav/core/geometry.h"

namespace autonav::core {

// Obstacles as axis-aligned rectangles in world coordinates, before inflation, with the
// provenance comments of the file they came from and, when known, the extent of the map.
struct Obstacles {
  std::vector<Rect> rects;
  std::vector<std::string> comments;  // without the leading "# "
  std::optional<Rect> bounds;         // the map's extent, recorded by an-analyze
};

// A way-point path: start first, goal last.
struct Plan {
  std::vector<Vec2> points;
};

}  // namespace autonav::core
