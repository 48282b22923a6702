// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "autonav/core/pose2.h"
#include "autonav/grid/map.h"
#include "autonav/slam/probability_grid.h"
#include "autonav/slam/range_data.h"

namespace autonav::slam {

// How the final map is drawn from all scans at their final poses, in one of two models:
// - "ratio" (default): the counting model of Hähnel et al. — a cell is occupied when at least
//   `occupied_ratio` of the beams that reached it ended in it, free when beams crossed it less
//   often than that, unknown when none reached it. With sparse logs it keeps walls whole: the odds
//   model lets the many grazing misses of later scans erase wall cells a few hits made.
// - "odds": a fresh probability grid with its own hit/miss odds, thresholded as map_server does
//   (occupied above occupied_thresh, free below free_thresh, unknown between).
struct MapOptions {
  double resolution = 0.05;
  int model = 0;  // 0: ratio, 1: odds
  double occupied_ratio = 0.25;
  double hit_probability = 0.7;
  double miss_probability = 0.4;
  double miss_margin = 0;  // m: RangeInserter's; for the probability grid only
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  int margin_cells = 2;  // unknown border kept around the observed area
};

// The probability grid of every scan (`scans` in the robot frame) inserted at `poses`.
ProbabilityGrid BuildProbabilityGrid(const std::vector<RangeData>& scans,
                                     const std::vector<core::Pose2>& poses,
                                     const MapOptions& options);

// The occupancy map of the same, cropped to the observed area plus the margin.
grid::Map BuildMap(const std::vector<RangeData>& scans, const std::vector<core::Pose2>& poses,
                   const MapOptions& options);

// The grid thresholded into a map (cropped as BuildMap does).
grid::Map ThresholdGrid(const ProbabilityGrid& grid, const MapOptions& options);

}  // namespace autonav::slam
