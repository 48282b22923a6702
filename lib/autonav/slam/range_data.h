// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "autonav/core/geometry.h"
#include "autonav/core/laser_scan.h"
#include "autonav/core/pose2.h"

namespace autonav::slam {

// One scan as points: `returns` are echoes (occupied at the end, free on the way), `misses` are
// beams without an echo cut to a fixed length (free on the way, nothing at the end). All in one
// frame, with the sensor at `origin`.
struct RangeData {
  core::Vec2 origin;
  std::vector<core::Vec2> returns;
  std::vector<core::Vec2> misses;
  // Points on the surface between the echoes of adjacent beams (RangeOptions::fill_gap): walls to
  // the submaps, nothing to the final map (which counts beams).
  std::vector<core::Vec2> fill;
};

struct RangeOptions {
  double min_range = 0.05;        // closer readings are the robot itself
  double max_range = 30;          // farther echoes are treated as misses
  double missing_ray_length = 5;  // how far a beam without an echo clears space
  // A run of at most this many beams without an echo, between two beams with echoes, is taken
  // for dropouts (a dark or shiny spot on a wall, not a window onto open space) and clears
  // nothing (0: every miss clears). It mends logs that lose echoes, where every lost echo would
  // otherwise clear a stretch of wall.
  int dropout_run = 3;
  // Two echoes of adjacent beams at most fill_gap apart lie on one surface, which is filled in
  // between them every fill_step (0: no fill). Sparse beams put a wall's echoes centimetres to
  // decimetres apart, and a scan that moved along the wall puts its own echoes in the same
  // pattern: against the bare echoes the robot's true motion along a corridor scores worse than
  // no motion at all (a synthetic hall: 0.34 against 0.51). Against the filled wall it does not.
  double fill_gap = 0.5;     // m
  double fill_step = 0.025;  // m
};

// The scan in the robot's frame: the laser's offset on the robot comes from the log (laser pose
// relative to the robot pose), readings at or beyond the scan's max_range or options.max_range are
// misses (but see dropout_run), readings below min_range and non-finite readings are dropped;
// the surface between adjacent echoes is filled in (fill_gap).
RangeData ScanToRangeData(const core::LaserScan& scan, const RangeOptions& options);

// `data` moved by `pose` (robot frame to the pose's parent frame).
RangeData Transform(const RangeData& data, const core::Pose2& pose);
std::vector<core::Vec2> Transform(const std::vector<core::Vec2>& points, const core::Pose2& pose);

// Keeps the first point that falls in each square voxel of side `size` (deterministic).
std::vector<core::Vec2> VoxelFilter(const std::vector<core::Vec2>& points, double size);

// Cartographer's adaptive voxel filter: points beyond max_range are dropped; a voxel filter of
// max_length is used when it keeps at least min_points, else the largest voxel size that does
// (found by bisection), so sparse scans are kept whole and dense ones are thinned.
struct AdaptiveVoxelOptions {
  double max_length = 0.5;
  int min_points = 200;
  double max_range = 50;
};
std::vector<core::Vec2> AdaptiveVoxelFilter(const std::vector<core::Vec2>& points,
                                            const AdaptiveVoxelOptions& options);

}  // namespace autonav::slam
