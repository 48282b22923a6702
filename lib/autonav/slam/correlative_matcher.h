// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "autonav/core/geometry.h"
#include "autonav/core/pose2.h"
#include "autonav/slam/likelihood_field.h"
#include "autonav/slam/probability_grid.h"

namespace autonav::slam {

struct ScanMatch {
  core::Pose2 pose;
  double score = 0;  // mean probability of the cells under the points, in [0.1, 0.9]
  // On the border of the search window (an outermost translation or angle): the best pose may
  // lie beyond the window, so the match is no evidence of where the scan belongs. Aliased places
  // (corridors at a fixed pitch, a maze) put their wrong matches there.
  bool at_window_edge = false;
};

// Cartographer's real-time correlative scan matcher: an exhaustive search over every whole-cell
// translation within ±linear_window and every angular step within ±angular_window of the prior,
// scoring the mean probability under the points. Each candidate's score is multiplied by
// exp(-(d² · translation_cost + a² · rotation_cost)) so that, among equally good fits, the one
// nearest the prior wins.
struct CorrelativeOptions {
  // The base window, before LocalSlamOptions' growth with the odometry motion: ±0.1 m and
  // ±0.1 rad hold a few standard deviations of a typical per-scan odometry error (the Radish
  // logs' noisy odometry: 4 cm and 0.03 rad) at a fifth of the cost of a ±0.25 m / ±0.35 rad
  // window, with the same matches.
  double linear_window = 0.1;   // metres
  double angular_window = 0.1;  // radians
  // The penalty holds the match to the odometry where the walls pin nothing, as along a bare
  // corridor: much weaker, and local SLAM lags behind the odometry there scan after scan.
  double translation_cost = 25;     // per square metre
  double rotation_cost = 40;        // per square radian
  double min_angular_step = 0.004;  // radians; the step also follows the points' range
};

// The angular step that moves the farthest point by about one cell (as Cartographer chooses it).
double AngularSearchStep(const std::vector<core::Vec2>& points, double resolution, double min_step);

// `points` in the robot frame; `prior` the robot's pose in the grid's frame.
ScanMatch MatchCorrelative(const ProbabilityGrid& grid, const std::vector<core::Vec2>& points,
                           const core::Pose2& prior, const CorrelativeOptions& options);
// The same search scored on a likelihood field: the score is the field's mean under the points,
// in [0, 1]. With `coarse_candidates` > 0 it runs coarse to fine: the window is first searched on
// the field's coarse level (its cells and angular steps coarse_factor times larger), and only
// around the best `coarse_candidates` coarse poses (two coarse steps apart at least) on the fine
// level; 0 searches every fine candidate.
ScanMatch MatchField(const LikelihoodField& field, const std::vector<core::Vec2>& points,
                     const core::Pose2& prior, const CorrelativeOptions& options,
                     int coarse_candidates);

}  // namespace autonav::slam
