// SPDX-License-Identifier: MIT
#include "autonav/sim/ray_caster.h"

namespace autonav::sim {

RayCaster::RayCaster(const grid::Map& map, bool unknown_blocks)
    : map_(map), blocked_(static_cast<size_t>(map.CellCount())) {
  const auto& cells = map.cells();
  for (size_t k = 0; k < cells.size(); ++k) {
    blocked_[k] =
        cells[k] == grid::Cell::kOccupied || (unknown_blocks && cells[k] == grid::Cell::kUnknown);
  }
}

}  // namespace autonav::sim
