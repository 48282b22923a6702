// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <string>

#include "autonav/grid/map.h"
#include "autonav/io/grid_limit.h"

namespace autonav::io {

// Reads a MovingAI benchmark map ("type octile / height H / width W / map" then H rows, the first
// at the top). '.', 'G' and 'S' are free; '@', 'O', 'T' and 'W' are blocked (water is not
// traversable for a ground robot). Each cell is `cell_size` metres, origin (0, 0). Refuses maps
// of more than `max_cells` cells before allocating, and allocates only as the rows arrive.
grid::Map ReadMovingAiMap(std::istream& in, const std::string& source, double cell_size = 1.0,
                          long long max_cells = kDefaultMaxCells);

}  // namespace autonav::io
