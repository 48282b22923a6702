// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "autonav/core/laser_scan.h"
#include "autonav/core/pose2.h"
#include "autonav/core/trajectory.h"
#include "autonav/slam/slam.h"

namespace autonav::slam {

// Scans paired with poses from a known trajectory (mapping with known poses, no SLAM).
struct PosedScans {
  std::vector<RangeData> data;  // robot frame, filtered as SLAM filters its nodes
  std::vector<core::Pose2> poses;
  std::vector<double> times;  // the scans' times
  long long unmatched = 0;    // scans with no trajectory pose within max_dt
};

// Each scan takes the trajectory pose nearest in time, if one lies within max_dt seconds.
PosedScans PairWithKnownPoses(const std::vector<core::LaserScan>& scans,
                              const core::Trajectory& trajectory, double max_dt,
                              const SlamOptions& options);

}  // namespace autonav::slam
