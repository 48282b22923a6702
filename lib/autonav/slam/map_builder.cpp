// SPDX-License-Identifier: MIT
#include "autonav/slam/map_builder.h"

#include "autonav/slam/range_inserter.h"

namespace autonav::slam {

ProbabilityGrid BuildProbabilityGrid(const std::vector<RangeData>& scans,
                                     const std::vector<core::Pose2>& poses,
                                     const MapOptions& options) {
  RangeInserter inserter(options.hit_probability, options.miss_probability);
  core::Vec2 center = poses.empty() ? core::Vec2{} : poses.front().position();
  ProbabilityGrid grid(options.resolution, center);
  for (size_t k = 0; k < scans.size() && k < poses.size(); ++k)
    inserter.Insert(Transform(scans[k], poses[k]), &grid);
  return grid;
}

grid::Map ThresholdGrid(const ProbabilityGrid& grid, const MapOptions& options) {
  int i0, j0, i1, j1;
  grid.KnownBounds(&i0, &j0, &i1, &j1);
  const int m = options.margin_cells;
  i0 -= m, j0 -= m, i1 += m, j1 += m;
  const double res = grid.resolution();
  grid::Map map(i1 - i0, j1 - j0, res, {grid.origin().x + i0 * res, grid.origin().y + j0 * res},
                grid::Cell::kUnknown);
  for (int j = j0; j < j1; ++j) {
    for (int i = i0; i < i1; ++i) {
      if (!grid.IsKnown(i, j)) continue;
      double p = grid.Probability(i, j);
      if (p > options.occupied_thresh)
        map.set(i - i0, j - j0, grid::Cell::kOccupied);
      else if (p < options.free_thresh)
        map.set(i - i0, j - j0, grid::Cell::kFree);
    }
  }
  return map;
}

grid::Map BuildMap(const std::vector<RangeData>& scans, const std::vector<core::Pose2>& poses,
                   const MapOptions& options) {
  return ThresholdGrid(BuildProbabilityGrid(scans, poses, options), options);
}

}  // namespace autonav::slam
