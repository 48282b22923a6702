// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "autonav/core/geometry.h"
#include "autonav/core/pose2.h"
#include "autonav/slam/correlative_matcher.h"
#include "autonav/slam/probability_grid.h"

namespace autonav::slam {

// The grid at one level of the branch-and-bound pyramid: position (i, j) bounds the maximum of
// the base grid over the 2^depth × 2^depth cells [i, i + w) × [j, j + w), so a candidate's score
// here bounds the score of every finer candidate it stands for. Values are probabilities in
// 0..255. Only the box of known cells is covered, padded by `pad` ≥ w − 1 cells below and left:
// a grown submap is mostly empty capacity. Every level of a stack has the same padding and
// extent, so a scan point's column and row are the same on all of them.
//
// A level stores one value per 2^shift × 2^shift block of positions: the maximum over the
// windows of every position in the block, a bound looser by (2^shift − 1) cells, on 4^shift times
// fewer bytes. The pyramid's deep levels bound wide candidates, whose windows are many cells
// wide already; stored per position, the seven levels of a submap took seven bytes per cell, more
// than all else an-slam keeps.
class PrecomputationGrid {
 public:
  PrecomputationGrid(const ProbabilityGrid& grid, int depth, int pad, int shift = 0);

  int width() const { return width_; }  // positions: of the known area plus the padding
  int height() const { return height_; }
  int shift() const { return shift_; }
  int stored_width() const { return stored_width_; }
  // Where base-grid cell (i, j) is: position (Column(i), Row(j)), stored at index
  // (Row >> shift) · stored_width() + (Column >> shift) of data() when it lies inside
  // [0, width()) × [0, height()) (outside, every value is 0).
  int Column(int i) const { return i + pad_ - i0_; }
  int Row(int j) const { return j + pad_ - j0_; }
  const uint8_t* data() const { return cells_.data(); }
  size_t bytes() const { return cells_.size(); }

 private:
  int pad_;
  int i0_ = 0, j0_ = 0;  // the known box's corner in base-grid cells
  int width_;
  int height_;
  int shift_;
  int stored_width_;
  std::vector<uint8_t> cells_;
};

// The grids of depth 0..max_depth-1 for one submap, all with the same layout; level d stores
// blocks of 2^max(0, d - 2) positions (its bound is then at most 25 % wider than its window).
struct PrecomputationStack {
  PrecomputationStack(const ProbabilityGrid& grid, int max_depth);
  std::vector<PrecomputationGrid> levels;
  size_t bytes() const;
};

struct BranchAndBoundOptions {
  double linear_window = 5;        // metres, each side of the initial estimate
  double angular_window = 0.5236;  // radians (30°)
  double min_angular_step = 0.004;
  int depth = 7;  // levels of the pyramid at most (a narrow window uses fewer)
};

// Cartographer's fast correlative scan matcher (Olson's multi-resolution search made exact by
// branch and bound): the best whole-cell translation and angular step of `points` (robot frame)
// within the windows around `initial`, or nothing when no candidate scores at least min_score.
// The result equals an exhaustive search over the same candidates.
std::optional<ScanMatch> MatchBranchAndBound(const ProbabilityGrid& grid,
                                             const PrecomputationStack& stack,
                                             const std::vector<core::Vec2>& points,
                                             const core::Pose2& initial, double min_score,
                                             const BranchAndBoundOptions& options);

// The exhaustive search over the same candidates and scores, for tests.
std::optional<ScanMatch> MatchBruteForce(const ProbabilityGrid& grid,
                                         const std::vector<core::Vec2>& points,
                                         const core::Pose2& initial, double min_score,
                                         const BranchAndBoundOptions& options);

}  // namespace autonav::slam
