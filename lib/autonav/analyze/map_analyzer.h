// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "autonav/core/obstacles.h"
#include "autonav/core/stats.h"
#include "autonav/grid/map.h"

namespace autonav::analyze {

// Options of the Map-Analyzer (an-analyze).
struct AnalyzeOptions {
  std::string method = "cover";      // a CoverMethods() name
  std::string unknown = "obstacle";  // obstacle | free: how unknown cells count
  double max_overcover = 0;          // merge boxes while their free share stays <= this (0..1)

  // Registers --method, --unknown and --max-overcover.
  void Register(CLI::App& app);
  // Throws core::UsageError for an unknown method (listing the valid ones) or a bad value.
  void Validate() const;
};

// What the analyzer found, in cells of the map and in square metres.
struct AnalyzeResult {
  core::Obstacles obstacles;  // rectangles in world metres, sorted, with provenance comments
  long long boxes_before_merge = 0;
  long long blocked_cells = 0;
  long long covered_cells = 0;      // cells inside at least one rectangle
  long long overcover_cells = 0;    // covered cells that are not blocked
  long long uncovered_blocked = 0;  // blocked cells outside every rectangle (0 for every method)
  double cell_area = 0;             // square metres per cell

  // Adds the counts and areas to `stats` (rectangles, blocked_area, covered_area, ...).
  void AddTo(core::Stats* stats) const;
  // "37 rectangles (cover), blocked 12.3 m2, covered 12.3 m2, over-coverage 0 m2 (0%)".
  std::string Summary(const std::string& method) const;
};

// The Map-Analyzer: turns the blocked cells of `map` into axis-aligned rectangles with the method
// `options.method`, then merges them as `max_overcover` allows. Rectangles are unions of whole
// cells (xmin = origin.x + i0 * resolution, ...), in scan order of their lower-left corner. The
// comments record the method, `map_name` and the map's bounds. Throws core::UsageError for an
// unknown method or a bad option value.
AnalyzeResult Analyze(const grid::Map& map, const AnalyzeOptions& options,
                      const std::string& map_name);

}  // namespace autonav::analyze
