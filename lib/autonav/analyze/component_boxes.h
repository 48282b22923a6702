// SPDX-License-Identifier: MIT
#pragma once

#include "autonav/analyze/cover_method.h"

namespace autonav::analyze {

// The paper's Map-Analyzer: one bounding box per 8-connected component of blocked cells. Simple
// and few boxes, but a box may cover much free space (a closed ring of walls covers its inside).
class ComponentBoxes : public CoverMethod {
 public:
  std::vector<CellBox> Cover(const BlockedGrid& grid) const override;
};

}  // namespace autonav::analyze
