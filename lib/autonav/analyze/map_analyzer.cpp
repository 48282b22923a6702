// SPDX-License-Identifier: MIT
#include "autonav/analyze/map_analyzer.h"

#include <algorithm>

#include "autonav/analyze/box_merger.h"
#include "autonav/analyze/cover_method.h"
#include "autonav/app/checks.h"
#include "autonav/core/error.h"
#include "autonav/core/format.h"

namespace autonav::analyze {
namespace {

// Counts covered cells with a 2-D difference array: O(cells + boxes) whatever the overlap.
void CountCoverage(const BlockedGrid& grid, const std::vector<CellBox>& boxes, AnalyzeResult* r) {
  const int w = grid.width(), h = grid.height();
  const size_t stride = w + 1;
  std::vector<int32_t> diff(stride * (h + 1), 0);
  for (const CellBox& b : boxes) {
    diff[b.j0 * stride + b.i0] += 1;
    diff[b.j0 * stride + b.i1] -= 1;
    diff[b.j1 * stride + b.i0] -= 1;
    diff[b.j1 * stride + b.i1] += 1;
  }
  std::vector<int32_t> below(w, 0);  // running column sums of the rows below
  for (int j = 0; j < h; ++j) {
    int32_t run = 0;
    for (int i = 0; i < w; ++i) {
      run += diff[j * stride + i];
      below[i] += run;
      bool covered = below[i] > 0, blocked = grid.at(i, j);
      r->blocked_cells += blocked;
      r->covered_cells += covered;
      r->overcover_cells += covered && !blocked;
      r->uncovered_blocked += blocked && !covered;
    }
  }
}

std::string Area(double m2) { return core::FormatFixed(m2, 4) + " m2"; }

}  // namespace

void AnalyzeOptions::Register(CLI::App& app) {
  std::string names;
  for (const auto& m : CoverMethods()) names += std::string("\n  ") + m.name + ": " + m.description;
  app.add_option("--method", method, "How to turn blocked cells into rectangles:" + names)
      ->capture_default_str();
  app.add_option("--unknown", unknown, "How unknown cells count: obstacle or free")
      ->capture_default_str()
      ->check(CLI::IsMember({"obstacle", "free"}));
  app.add_option("--max-overcover", max_overcover,
                 "Merge rectangles into their bounding box while its non-blocked share stays at "
                 "most this (0 keeps the cover exact)")
      ->capture_default_str()
      ->check(app::Within(0.0, 1.0));
}

void AnalyzeOptions::Validate() const {
  MakeCoverMethod(method);
  if (unknown != "obstacle" && unknown != "free") {
    throw core::UsageError("--unknown: expected obstacle or free, got '" + unknown + "'");
  }
  if (!(max_overcover >= 0 && max_overcover <= 1)) {
    throw core::UsageError("--max-overcover: expected a number in [0, 1]");
  }
}

void AnalyzeResult::AddTo(core::Stats* stats) const {
  stats->Set("rectangles", static_cast<long long>(obstacles.rects.size()));
  stats->Set("rectangles_before_merge", boxes_before_merge);
  stats->Set("blocked_cells", blocked_cells);
  stats->Set("blocked_area", blocked_cells * cell_area);
  stats->Set("covered_area", covered_cells * cell_area);
  stats->Set("overcover_area", overcover_cells * cell_area);
  stats->Set("overcover_ratio",
             covered_cells > 0 ? static_cast<double>(overcover_cells) / covered_cells : 0.0);
}

std::string AnalyzeResult::Summary(const std::string& method) const {
  double pct = covered_cells > 0 ? 100.0 * overcover_cells / covered_cells : 0.0;
  return std::to_string(obstacles.rects.size()) + " rectangles (" + method + "), blocked " +
         Area(blocked_cells * cell_area) + ", covered " + Area(covered_cells * cell_area) +
         ", over-coverage " + Area(overcover_cells * cell_area) + " (" + core::FormatFixed(pct, 2) +
         "%)";
}

AnalyzeResult Analyze(const grid::Map& map, const AnalyzeOptions& options,
                      const std::string& map_name) {
  options.Validate();
  auto method = MakeCoverMethod(options.method);
  BlockedGrid grid(map, options.unknown == "obstacle");
  std::vector<CellBox> boxes = method->Cover(grid);
  AnalyzeResult result;
  result.boxes_before_merge = static_cast<long long>(boxes.size());
  boxes = BoxMerger(grid, options.max_overcover).Merge(std::move(boxes));
  std::sort(boxes.begin(), boxes.end());
  CountCoverage(grid, boxes, &result);
  result.cell_area = map.resolution() * map.resolution();

  core::Obstacles& obs = result.obstacles;
  const core::Rect bounds = map.Bounds();
  obs.bounds = bounds;
  obs.comments = {
      "autonav an-analyze method=" + options.method + " unknown=" + options.unknown +
          " max_overcover=" + core::FormatFixed(options.max_overcover),
      "map=" + map_name,
      "bounds=" + core::FormatFixed(bounds.xmin) + "," + core::FormatFixed(bounds.ymin) + "," +
          core::FormatFixed(bounds.xmax) + "," + core::FormatFixed(bounds.ymax),
  };
  for (const CellBox& b : boxes) {
    core::Rect lo = map.CellRect(b.i0, b.j0), hi = map.CellRect(b.i1 - 1, b.j1 - 1);
    obs.rects.push_back({lo.xmin, lo.ymin, hi.xmax, hi.ymax});
  }
  return result;
}

}  // namespace autonav::analyze
