// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "autonav/core/laser_scan.h"
#include "autonav/core/pose2.h"
#include "autonav/localize/localize_options.h"

namespace autonav::localize {

// The beams of one scan that the sensor model scores, precomputed once per scan so that scoring
// a particle costs a rotation and a table look-up per beam. Coordinates are in the robot frame
// (the laser's mount on the robot is folded in).
struct ScanBeams {
  core::Pose2 mount;       // the laser in the robot frame
  double range_max = 0;    // readings at or beyond it are "no echo"
  std::vector<double> ex;  // end point of each echo beam, robot frame
  std::vector<double> ey;
  std::vector<double> range;      // every selected valid beam: its reading (range_max: no echo)
  std::vector<double> angle;      // and its direction in the robot frame
  std::vector<double> cos_angle;  // cos and sin of `angle`
  std::vector<double> sin_angle;
  int selected = 0;  // beams looked at (at most options.beams)
  int echoes() const { return static_cast<int>(ex.size()); }
};

// Picks at most options.beams evenly spaced beams of `scan` (amcl's max_beams rule: a stride
// of (n - 1) / (beams - 1) over all beams), drops readings that are not finite, at or below
// range_min, and keeps no-echo readings (at or beyond the maximum range) only as such.
ScanBeams PrepareBeams(const core::LaserScan& scan, const SensorOptions& options);

}  // namespace autonav::localize
