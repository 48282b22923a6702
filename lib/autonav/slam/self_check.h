// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "autonav/core/geometry.h"
#include "autonav/core/pose2.h"
#include "autonav/core/stats.h"
#include "autonav/slam/range_data.h"

namespace autonav::slam {

// SLAM's check of its own result, without any truth. A map whose loops did not close has walls
// twice, a little apart: a scan from one pass then fits the other passes' echoes only away from
// where SLAM put it. Each sampled node (`samples`, spread evenly) is scored against the echoes of
// the nodes of other passes near it — at least `revisit_gap` metres of travel away, within
// `radius` — on their likelihood field (only echoes seen from the node's side of a surface), at its
// pose and at the best pose within ±`window` / ±`angular_window` (MatchField). When the best pose
// fits (score at least `min_fit`: the other passes saw what this scan sees) and is not on the
// window's border (an alias), the node agrees with them if its own pose scores at least `agreement`
// of the best; the map is consistent while at most `max_disagreeing` of the compared nodes
// disagree, doubtful up to `max_doubtful` (a few places where passes disagree by decimetres: look
// at them), inconsistent beyond. On maps within 0.05-0.09 m of the Radish references at most a few
// per cent of the compared nodes disagree; on the same logs without loop closure 36-81 %. A node
// that no other pass saw says nothing here: local SLAM's own trouble shows in its unsure matches.
struct SelfCheckOptions {
  int samples = 300;
  double revisit_gap = 10;  // m of travel
  double radius = 4;        // m
  int max_neighbours = 12;  // the nearest other-pass nodes that form the map
  int min_neighbours = 2;
  double window = 0.5, angular_window = 0.15;  // m, rad
  double min_fit = 0.4;
  double agreement = 0.7;
  double max_disagreeing = 0.05;  // share of the compared nodes
  double max_doubtful = 0.15;
  // A step between consecutive scans that SLAM made so differently from the odometry (by more
  // than these) is a jump: a wheel that slipped, or a scan match that went wrong.
  double jump_translation = 0.5;  // m
  double jump_rotation = 0.26;    // rad (15°)
  int threads = 1;                // places checked side by side (0: every hardware thread)
};

struct SelfCheck {
  int sampled = 0;
  int compared = 0;  // sampled nodes that other passes saw alike (min_fit)
  int disagreeing = 0;
  double agreement_median = 1;             // own score over best, over the compared nodes
  double shift_median = 0, shift_p90 = 0;  // m: how far the best pose is, over the same
  double worst_agreement = 1;
  core::Vec2 worst;  // the node that agreed least
  // From local SLAM: scans whose match was unsure (LocalResult::unsure).
  long long unsure_matches = 0;
  long long matched = 0;
  // SLAM's steps against the odometry's (CompareWithOdometry); steps = 0: no odometry compared.
  long long steps = 0;
  long long jumps = 0;
  double largest_step_translation = 0, largest_step_rotation = 0;  // m, rad: the largest gaps
  double largest_jump_t = 0;  // time of the scan that ends the step most unlike the odometry
  bool consistent = true;
  bool doubtful = false;  // not consistent, but within max_doubtful
  // Whether --strict should fail: inconsistent beyond doubt.
  bool failed() const { return !consistent && !doubtful; }

  // One line: the verdict and the figures behind it.
  std::string Verdict() const;
  // check_* entries for --stats.
  void AddTo(core::Stats* stats) const;
};

// Compares each step of `trajectory` (scan to scan) with the same step of `odometry` (one pose per
// scan, the same scans) and fills the step and jump figures of `check`.
void CompareWithOdometry(const std::vector<double>& times, const std::vector<core::Pose2>& odometry,
                         const std::vector<core::Pose2>& trajectory,
                         const SelfCheckOptions& options, SelfCheck* check);

// `scans` (robot frame) at `poses`; `travel` is each node's distance along the trajectory.
SelfCheck CheckRevisits(const std::vector<RangeData>& scans, const std::vector<core::Pose2>& poses,
                        const std::vector<double>& travel, const SelfCheckOptions& options);

}  // namespace autonav::slam
