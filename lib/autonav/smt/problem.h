// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "autonav/core/geometry.h"
#include "autonav/core/obstacles.h"

namespace autonav::smt {

// What an-encode is asked: a path of `steps` moves from `start` to `goal`, each move shorter than
// `max_step` along both axes, for a disc of radius `inflate` kept `margin` further from every
// obstacle and inside `bounds` (nullopt: the obstacle file's `# bounds=`, else a box around the
// obstacles, start and goal). `prune` nullopt means the encoder's default. `objective` "length"
// adds an OMT objective: the path length in `metric` ("euclid": each segment's norm bounded by a
// `polygon`-gon, "l1" or "linf" exactly; smt/objective.h).
struct EncodeOptions {
  core::Vec2 start;
  core::Vec2 goal;
  int steps = 0;
  double max_step = 0;
  double inflate = 0;
  double margin = 1e-3;
  std::optional<core::Rect> bounds;
  std::string encoding = "lra-faces";
  std::optional<bool> prune;
  // With pruning, also the geodesic test (smt/encodings.md): obstacles that block the way from
  // the start or to the goal leave out the pairs behind them. Exact, like the box test.
  bool geodesic = true;
  // With the geodesic test, keep a pair only when both its forward and its backward test keep it
  // (the band of segments that can lie near the obstacle on a path from start to goal), plus the
  // `forced` pairs. Not exact on its own: fewer constraints, so unsat stays unsat, but a model
  // may cut through a dropped obstacle. For lazy loops that check every plan and force the pairs
  // it breaks (an-plan --algo smt --lazy).
  bool geodesic_band = false;
  std::vector<std::pair<int, int>> forced;  // (segment t, obstacle k) kept whatever the pruning
  std::string objective = "none";
  std::string metric = "euclid";
  int polygon = 16;
};

// A (segment, obstacle) pair that needs an obstacle constraint: segment t joins way-points t and
// t + 1.
struct SegmentObstacle {
  int t = 0;
  int k = 0;
};

// The checked, resolved problem every encoder works from. The derived constants (shrunk bounds,
// inflated rectangles) lie on a 1e-9 m decimal grid, rounded so that the formula is never less
// safe than the computed values (obstacles outward, bounds inward) beyond 1e-12 relative noise.
struct Problem {
  EncodeOptions options;
  std::string source;  // the obstacle file, for messages
  int obstacle_count = 0;
  core::Rect map_bounds;               // before shrinking
  std::string bounds_origin;           // "--bounds", "file" or "box"
  core::Rect waypoint_bounds;          // map_bounds shrunk by inflate + margin
  std::vector<core::Rect> inflated;    // obstacle k inflated by inflate + margin
  bool pruned = false;                 // whether `pairs` left out unreachable pairs
  std::vector<SegmentObstacle> pairs;  // ordered by t, then k
  long long box_pairs = 0;             // pairs the reachable boxes alone keep
  int geodesic_split = -1;             // geodesic pruning: steps t < split tested from the start
  double geodesic_cell = 0;            // its grid's cell side (0: not used)
  bool trivially_infeasible = false;   // L-inf(start, goal) >= steps * max_step

  double clearance() const { return options.inflate + options.margin; }
  long long pair_total() const { return 1LL * options.steps * obstacle_count; }
};

// Validates `options` against `obstacles` (read from `source`) and resolves the geometry.
// Throws core::UsageError for bad values and core::InputError (naming `source`) when the start or
// goal lies inside an inflated obstacle.
Problem MakeProblem(const EncodeOptions& options, const core::Obstacles& obstacles,
                    const std::string& source, bool prune);

// A closed box holding every place way-point t can reach: within L-inf distance t * max_step of
// the start, (steps - t) * max_step of the goal (every model ends at the goal) and inside the
// way-point bounds, widened by 1e-6 m against rounding; nullopt when empty.
std::optional<core::Rect> ReachableBox(const Problem& problem, int t);

// The fewest moves a plan of the query can have, by the geodesic argument of smt/encodings.md:
// the goal's cell is g BFS moves from the start's through cells that are not wholly inside an
// inflated obstacle, and M moves cover at most M * V / h + 2 of them. nullopt when no such path of
// cells joins them: then no M has a plan. `problem.options.steps` plays no part.
std::optional<int> GeodesicStepBound(const Problem& problem);

// The decimal grid of the derived constants: the largest grid value <= v, the smallest >= v,
// except that a grid value within 1e-12 (relative) of v counts as v. Values beyond 1e6 stay.
double SnapDown(double v);
double SnapUp(double v);

}  // namespace autonav::smt
