// SPDX-License-Identifier: MIT
#include "autonav/slam/map_builder.h"

#include "autonav/slam/range_inserter.h"

#include <cstdint>

namespace autonav::slam {

ProbabilityGrid BuildProbabilityGrid(const std::vector<RangeData>& scans,
                                     const std::vector<core::Pose2>& poses,
                                     const MapOptions& options) {
  RangeInserter inserter(options.hit_probability, options.miss_probability, options.miss_margin);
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

namespace {

// The counting model: hits and beams-through per cell, each cell counted once per scan.
grid::Map BuildRatioMap(const std::vector<RangeData>& scans, const std::vector<core::Pose2>& poses,
                        const MapOptions& options) {
  const size_t n = std::min(scans.size(), poses.size());
  std::vector<RangeData> world;
  core::Vec2 center = n == 0 ? core::Vec2{} : poses.front().position();
  ProbabilityGrid frame(options.resolution, center);  // its geometry only
  for (size_t k = 0; k < n; ++k) {
    world.push_back(Transform(scans[k], poses[k]));
    frame.GrowToInclude(world.back().origin);
    for (const core::Vec2& p : world.back().returns) frame.GrowToInclude(p);
    for (const core::Vec2& p : world.back().misses) frame.GrowToInclude(p);
  }
  const size_t cells = static_cast<size_t>(frame.width()) * frame.height();
  std::vector<uint32_t> hits(cells, 0), misses(cells, 0), seen(cells, 0);
  auto index = [&](int i, int j) { return static_cast<size_t>(j) * frame.width() + i; };
  for (size_t k = 0; k < n; ++k) {
    const auto scan_id = static_cast<uint32_t>(k + 1);
    for (const core::Vec2& p : world[k].returns) {
      int i, j;
      frame.CellOf(p, &i, &j);
      if (seen[index(i, j)] != scan_id) ++hits[index(i, j)], seen[index(i, j)] = scan_id;
    }
    auto miss = [&](int i, int j) {
      if (!frame.InBounds(i, j) || seen[index(i, j)] == scan_id) return;
      ++misses[index(i, j)];
      seen[index(i, j)] = scan_id;
    };
    for (const core::Vec2& p : world[k].returns) TraceCells(frame, world[k].origin, p, miss);
    for (const core::Vec2& p : world[k].misses) TraceCells(frame, world[k].origin, p, miss);
  }
  // Observed cells become known in the frame, at the two extremes, for ThresholdGrid to crop.
  for (int j = 0; j < frame.height(); ++j) {
    for (int i = 0; i < frame.width(); ++i) {
      const uint32_t h = hits[index(i, j)], m = misses[index(i, j)];
      if (h + m == 0) continue;
      bool occupied = h > 0 && h >= options.occupied_ratio * (h + m);
      frame.SetProbability(i, j, occupied ? kMaxProbability : kMinProbability);
    }
  }
  MapOptions threshold = options;
  threshold.occupied_thresh = 0.5, threshold.free_thresh = 0.5;
  return ThresholdGrid(frame, threshold);
}

}  // namespace

grid::Map BuildMap(const std::vector<RangeData>& scans, const std::vector<core::Pose2>& poses,
                   const MapOptions& options) {
  if (options.model == 0) return BuildRatioMap(scans, poses, options);
  return ThresholdGrid(BuildProbabilityGrid(scans, poses, options), options);
}

}  // namespace autonav::slam
