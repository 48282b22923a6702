// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <string>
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
  long long unmatched_scans = 0;  // with known poses: scans that had none
  // The log carried no odometry (HasNoOdometry): it was mapped by scan matching alone.
  bool no_odometry = false;
  SelfCheck check;  // SLAM's check of its own result (not with known poses)
};

// Whether the scans carry no odometry: more than one scan, and every one at the same robot pose
// (a log whose poses are all zero, RAWLASER1 without ODOM), or none with a pose at all.
bool HasNoOdometry(const std::vector<core::LaserScan>& scans);

// Mapping with known poses (no SLAM): each scan at the pose of `known` nearest in time within
// max_dt; the trajectory holds the poses used, the stats the scans with and without one.
// A core::InputError naming `known_source` when no scan has a pose.
SlamResult MapWithKnownPoses(const std::vector<core::LaserScan>& scans,
                             const core::Trajectory& known, const std::string& known_source,
                             double max_dt, const SlamOptions& options);

// SLAM over the scans (in time order); `progress(done, total)` is called now and then. Scans
// without odometry (HasNoOdometry) are matched from a constant-velocity prediction in a wide
// window (LocalSlamOptions::no_odometry).
SlamResult RunSlam(const std::vector<core::LaserScan>& scans, const SlamOptions& options,
                   const std::function<void(size_t, size_t)>& progress = {});

}  // namespace autonav::slam
