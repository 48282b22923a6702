// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "autonav/core/laser_scan.h"
#include "autonav/core/stats.h"
#include "autonav/core/trajectory.h"

namespace autonav::eval {

// How well a trajectory agrees with its own scans, without any truth: each scan is refined
// (slam::RefineScanPose, weak prior) against the map of the scans of its `neighbours` nearest
// poses in log order, at their trajectory poses, and the correction is what its scan asks for.
// A perfect trajectory scores the matcher's own floor (about 0.2 cells on exact simulated
// scans); a reference trajectory scores its own noise — which is how the Radish "corrected"
// poses are judged as ground truth ("no worse than the reference's own noise"). The refinement
// reaches about two cells: it measures noise, not gross errors.
//
// With `revisits` > 0 it asks the same across visits instead: each scan is refined against the
// map of every scan more than `revisits` scans away in log order whose pose is within
// `revisit_radius` — the robot's other passes through the same place — so that a trajectory
// whose loops do not close (a doubled wall) scores its misalignment. Scans with fewer than
// `min_revisit_scans` such scans are left out (counted in `unrevisited`).
struct ScanConsistencyOptions {
  int neighbours = 10;        // on each side
  int revisits = 0;           // > 0: the cross-visit map, scans this far apart in log order
  double revisit_radius = 5;  // m
  int min_revisit_scans = 3;
  double resolution = 0.05;    // m, of the neighbours' map
  double max_dt = 0.05;        // s, scan time to trajectory pose
  double prior_weight = 0.01;  // of the refinement's pull back to the trajectory pose
};

struct ScanConsistency {
  int poses = 0;
  int unmatched = 0;    // scans without a trajectory pose within max_dt
  int unrevisited = 0;  // revisits mode: scans without enough other-visit scans near them
  // Per pose: |correction| (m) and its rotation (rad).
  std::vector<double> translation, rotation;
  // Per consecutive pair: |correction(k+1) − correction(k)| in the world frame (m); both scans
  // must have been evaluated.
  std::vector<double> pair_translation;
  // Every evaluated scan at the pose its refinement asks for (an-eval scans -o).
  core::Trajectory corrected;
};

// `trajectory_source` names the trajectory in errors (fewer than two scans with a pose).
ScanConsistency EvaluateScanConsistency(const std::vector<core::LaserScan>& scans,
                                        const core::Trajectory& trajectory,
                                        const ScanConsistencyOptions& options,
                                        const std::string& trajectory_source);

// poses, unmatched, [unrevisited, revisits], pose_median, pose_rms, pose_max, rot_rms_deg,
// pair_median, pair_rms.
core::Stats ScanConsistencyStats(const ScanConsistency& c, const ScanConsistencyOptions& options);

}  // namespace autonav::eval
