// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "autonav/core/pose2.h"
#include "autonav/slam/range_data.h"
#include "autonav/slam/scan_refiner.h"
#include "autonav/slam/surface_model.h"

namespace autonav::slam {

// A last polish after the pose graph: scan-to-map alignment of every node against the map of all
// nodes, fused with the local-SLAM motion between consecutive nodes. Submaps are rigid, so the
// pose graph leaves the error that accumulated inside each submap; matching each scan against the
// whole map, where many passes overlap, averages it out. Each round builds the map at the current
// poses (the other nodes' echoes as points, or with `surface` = 0 a probability grid), refines
// every node against it (point-to-line, or Levenberg–Marquardt on the bicubic grid), and solves
// for poses that fit both the refined poses (as priors) and the local motion (as edges).
struct MapRefinementOptions {
  // One round does nearly all of it: further rounds move the Radish and replayed maps by a
  // millimetre or two either way, the simulated ones slightly back, and each costs a tenth of a run.
  int rounds = 1;
  double resolution = 0.05;
  double hit_probability = 0.75;
  double miss_probability = 0.4;
  double miss_margin = 0;  // m: see RangeInserter (off: no net gain measured)
  RefineOptions refine{1, 1, 1, 30};
  // Match against the echoes as points (SurfaceModel) instead of a grid: no half-cell bias. Each
  // node is matched against every other node's echoes (its own are taken out first).
  int surface = 1;
  SurfaceRefineOptions surface_refine;
  double prior_sigma_translation = 0.03, prior_sigma_rotation = 0.01;
  double motion_sigma_translation = 0.02, motion_sigma_rotation = 0.01;
  int threads = 1;  // nodes refined side by side (0: every hardware thread); the same result
};

// `poses` (global) are refined in place; `local` are the local SLAM poses of the same nodes (their
// consecutive differences are the motion edges); `scans` the robot-frame range data.
void RefineAgainstMap(const std::vector<RangeData>& scans, const std::vector<core::Pose2>& local,
                      const MapRefinementOptions& options, std::vector<core::Pose2>* poses);

}  // namespace autonav::slam
