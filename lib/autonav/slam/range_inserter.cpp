// SPDX-License-Identifier: MIT
#include "autonav/slam/range_inserter.h"

#include <cmath>

namespace autonav::slam {

RangeInserter::RangeInserter(double hit_probability, double miss_probability, double miss_margin)
    : hit_probability_(hit_probability),
      miss_probability_(miss_probability),
      miss_margin_(miss_margin),
      hit_table_(ComputeUpdateTable(Odds(static_cast<float>(hit_probability)))),
      miss_table_(ComputeUpdateTable(Odds(static_cast<float>(miss_probability)))) {}

void RangeInserter::Insert(const RangeData& data, ProbabilityGrid* grid) const {
  grid->GrowToInclude(data.origin);
  for (const core::Vec2& p : data.returns) grid->GrowToInclude(p);
  for (const core::Vec2& p : data.misses) grid->GrowToInclude(p);
  for (const core::Vec2& p : data.fill) grid->GrowToInclude(p);
  for (const auto* hits : {&data.returns, &data.fill}) {
    for (const core::Vec2& p : *hits) {
      int i, j;
      grid->CellOf(p, &i, &j);
      grid->ApplyTable(i, j, hit_table_);
    }
  }
  auto miss = [&](int i, int j) {
    if (grid->InBounds(i, j)) grid->ApplyTable(i, j, miss_table_);
  };
  for (const core::Vec2& p : data.returns) {
    const double dx = p.x - data.origin.x, dy = p.y - data.origin.y;
    const double length = std::hypot(dx, dy);
    if (miss_margin_ <= 0 || length <= 0) {
      TraceCells(*grid, data.origin, p, miss);
    } else if (length > miss_margin_) {
      const double f = (length - miss_margin_) / length;
      TraceCells(*grid, data.origin, {data.origin.x + f * dx, data.origin.y + f * dy}, miss);
    }
  }
  for (const core::Vec2& p : data.misses) {
    TraceCells(*grid, data.origin, p, miss);
    int i, j;
    grid->CellOf(p, &i, &j);
    miss(i, j);
  }
  grid->FinishUpdate();
}

}  // namespace autonav::slam
