// SPDX-License-Identifier: MIT
#include "autonav/slam/map_builder.h"

#include "autonav/slam/range_inserter.h"

#include <algorithm>
#include <cmath>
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

// The counting model: hits and beams-through per cell, each cell counted once per scan. The
// counters cover the box of what the scans reach (not a grown grid, four times larger), 16 bits
// each (they saturate), and the once-per-scan test keeps a 16-bit scan stamp per cell: six bytes
// a cell, for maps of hundreds of metres.
grid::Map BuildRatioMap(const std::vector<RangeData>& scans, const std::vector<core::Pose2>& poses,
                        const MapOptions& options) {
  const size_t n = std::min(scans.size(), poses.size());
  const double res = options.resolution;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool any = false;
  auto cover = [&](const core::Vec2& p) {
    if (!any) x0 = x1 = p.x, y0 = y1 = p.y, any = true;
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  };
  for (size_t k = 0; k < n; ++k) {
    const RangeData world = Transform(scans[k], poses[k]);
    cover(world.origin);
    for (const core::Vec2& p : world.returns) cover(p);
    for (const core::Vec2& p : world.misses) cover(p);
  }
  // The box's cells on the resolution's lattice (as a grid whose origin is the first pose would
  // put them), one cell of slack on each side.
  const core::Vec2 anchor = n == 0 ? core::Vec2{} : poses.front().position();
  const double ox = anchor.x + (std::floor((x0 - anchor.x) / res) - 1) * res;
  const double oy = anchor.y + (std::floor((y0 - anchor.y) / res) - 1) * res;
  const int width = static_cast<int>(std::ceil((x1 - ox) / res)) + 2;
  const int height = static_cast<int>(std::ceil((y1 - oy) / res)) + 2;
  ProbabilityGrid frame = ProbabilityGrid::Box(res, {ox, oy}, width, height);
  const size_t cells = static_cast<size_t>(frame.width()) * frame.height();
  std::vector<uint16_t> hits(cells, 0), misses(cells, 0), seen(cells, 0);
  auto index = [&](int i, int j) { return static_cast<size_t>(j) * frame.width() + i; };
  auto bump = [](uint16_t& c) { c = c == UINT16_MAX ? c : static_cast<uint16_t>(c + 1); };
  for (size_t k = 0; k < n; ++k) {
    const RangeData world = Transform(scans[k], poses[k]);
    const auto stamp = static_cast<uint16_t>(k % UINT16_MAX + 1);
    for (const core::Vec2& p : world.returns) {
      int i, j;
      frame.CellOf(p, &i, &j);
      if (!frame.InBounds(i, j) || seen[index(i, j)] == stamp) continue;
      bump(hits[index(i, j)]);
      seen[index(i, j)] = stamp;
    }
    auto miss = [&](int i, int j) {
      if (!frame.InBounds(i, j) || seen[index(i, j)] == stamp) return;
      bump(misses[index(i, j)]);
      seen[index(i, j)] = stamp;
    };
    for (const core::Vec2& p : world.returns) TraceCells(frame, world.origin, p, miss);
    for (const core::Vec2& p : world.misses) TraceCells(frame, world.origin, p, miss);
  }
  seen = {};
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
