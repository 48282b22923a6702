// SPDX-License-Identifier: MIT
#pragma once

#include "autonav/analyze/cover_method.h"

namespace autonav::analyze {

// An exact cover of the blocked cells by few axis-aligned rectangles: boxes may overlap each
// other but never contain a free cell. Greedy: for each blocked cell not yet covered, in scan
// order (rows from the bottom, columns from the left), it grows candidate rectangles with that
// cell as lower-left corner over blocked cells — right-then-up, up-then-right and the largest
// one of the staircase between them — widens each to a maximal rectangle (also left and down
// over cells already covered), and keeps the one that covers the most uncovered cells. A last
// pass drops boxes that the others cover completely. Every step is O(1) on a summed-area table
// except counting and marking covered cells, so the work is about the total area of the boxes.
class GreedyCover : public CoverMethod {
 public:
  std::vector<CellBox> Cover(const BlockedGrid& grid) const override;
};

}  // namespace autonav::analyze
