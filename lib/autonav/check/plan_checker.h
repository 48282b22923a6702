// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>

#include "autonav/core/obstacles.h"
#include "autonav/grid/map.h"

namespace autonav::check {

// Options of an-check: the robot is a disc of radius `inflate` swept along each segment.
struct CheckOptions {
  double inflate = 0;               // robot radius, metres
  bool unknown_blocks = true;       // unknown cells count as obstacles
  std::optional<core::Vec2> start;  // when set, the plan must begin here
  std::optional<core::Vec2> goal;   // when set, the plan must end here
  double tolerance = 1e-6;          // metres, for the start and goal test
};

enum class Verdict { kValid, kCollides, kOutsideMap, kWrongStart, kWrongGoal };

struct CheckResult {
  Verdict verdict = Verdict::kValid;
  int segment = -1;      // index of the first offending segment (way-point for a single point)
  core::Vec2 where;      // the offending way-point, or the centre of the blocking cell
  double distance = 0;   // for kCollides: distance from the segment to that cell
  double length = 0;     // Euclidean length of the plan
  double clearance = 0;  // smallest segment-to-blocked-cell distance seen (within inflate + 1 m)
  std::string message;   // one line that says what is wrong, empty when valid
};

// Judges a plan against the occupancy grid itself, not the rectangles that produced it: the plan
// is valid when every segment swept by the disc stays at distance >= inflate from every blocked
// cell square (touching is allowed when inflate > 0), every way-point lies inside the map, and the
// plan starts and ends where required. A one-point plan is checked as a degenerate segment.
CheckResult CheckPlan(const grid::Map& map, const core::Plan& plan, const CheckOptions& options);

}  // namespace autonav::check
