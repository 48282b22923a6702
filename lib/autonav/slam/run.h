// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <vector>

#include "autonav/core/laser_scan.h"
#include "autonav/core/stats.h"
#include "autonav/core/trajectory.h"
#include "autonav/grid/map.h"
#include "autonav/slam/slam.h"

namespace autonav::slam {

// Appends the scans of a further log of the same run. Its odometry frame is unrelated to the
// previous log's, so its poses are moved to continue from the last scan's odometry pose (no
// motion across the seam; the scan matcher and loop closure find where the robot went).
void AppendRun(std::vector<core::LaserScan>* scans, std::vector<core::LaserScan> more);

struct SlamResult {
  grid::Map map;
  core::Trajectory trajectory;  // one pose per scan
  core::Stats stats;
};

// SLAM over the scans (in time order); `progress(done, total)` is called now and then.
SlamResult RunSlam(const std::vector<core::LaserScan>& scans, const SlamOptions& options,
                   const std::function<void(size_t, size_t)>& progress = {});

}  // namespace autonav::slam
