// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "autonav/core/pose2.h"
#include "autonav/grid/map.h"
#include "autonav/localize/distance_field.h"
#include "autonav/localize/scan_beams.h"

namespace autonav::localize {

// One scan of the recent past and where the estimate put the robot then.
struct ChainScan {
  std::vector<core::Vec2> echoes;  // end points in the robot frame (a subsample)
  std::vector<core::Vec2> sparse;  // every third of them, for the refinements' scores
  core::Pose2 pose;                // the estimate at that scan
};

// What an alias search found.
struct AliasResult {
  double estimate_fit = 0;           // the chain's fit at the estimate's poses
  std::optional<core::Pose2> alias;  // another place where the chain fits about as well
  double alias_fit = 0;              // the chain's fit there (when `alias` is set)
  // The paired comparison with the best alternative found: the sum over the chain's echoes of
  // (score at the estimate - score there), and the sum of its squares.
  double evidence = 0;
  double variance = 0;
};

// The check that keeps a particle filter from a confident wrong answer in a building of
// look-alike rooms: before its estimate is trusted, search the whole map for another pose
// where the recent scans, laid out as the estimate's path moved rigidly there, fit about as
// well. A filter weighs hypotheses by luck as well as evidence (resampling lets the shares of
// look-alike places drift until one is gone), so a hypothesis that holds all the weight proves
// nothing by itself; an independent search over the map does.
//
// The search scores the last few scans together at every free position of a coarse grid
// (every kGridStep metres, with room for the robot) and every kHeadingStep radians against a
// blurred likelihood field, refines the best distinct candidates away from the estimate on the
// last scan, then moves the whole chain rigidly onto the best of them (and onto the places
// earlier searches found), refines it there against a sharp field, and compares the per-echo
// scores with the estimate's (see Search).
class AliasSearch {
 public:
  static constexpr double kGridStep = 0.2;        // metres
  static constexpr double kHeadingStep = 0.0873;  // radians, 5 degrees
  static constexpr double kBlur = 0.2;            // metres, the coarse field's sigma
  static constexpr double kSharp = 0.05;          // metres, the fine field's (at least a cell)
  static constexpr double kApart = 0.75;          // metres: a candidate this close to the
                                                  // estimate (and within kApartHeading) is it
  static constexpr double kApartHeading = 0.35;   // radians, 20 degrees

  // The map and field must outlive the search.
  AliasSearch(const grid::Map& map, const DistanceField& field, double fit_distance);

  // `chain` runs from the oldest scan to the newest, whose pose is the estimate now. An alias
  // is reported unless the estimate explains clearly more of the chain's echoes (a paired sign
  // test over the echoes, each scoring 1 when it ends near a wall, -1 when its beam went
  // through one, else 0).
  // `known` are places (poses now) that earlier searches found: they are always examined.
  AliasResult Search(const std::deque<ChainScan>& chain,
                     const std::vector<core::Pose2>& known = {}) const;

 private:
  struct Evidence {
    double difference = 0;
    double variance = 0;
  };
  static Evidence Compare(const std::vector<int8_t>& estimate, const std::vector<int8_t>& alias);
  // Every echo's score (see Search) with the chain moved by `move`; false when the moved path
  // runs through an occupied cell.
  bool ChainScores(const std::deque<ChainScan>& chain, const core::Pose2& move,
                   std::vector<int8_t>* scores) const;
  // The blurred field's score of echoes `points` (robot frame) seen from `pose`.
  double Soft(const std::vector<core::Vec2>& points, const core::Pose2& pose,
              const std::vector<float>& table) const;
  // The same with the pose in cell units: position (px, py), rotation (c, s) scaled by 1/res.
  double SoftCells(const std::vector<core::Vec2>& points, double px, double py, double c, double s,
                   const std::vector<float>& table) const;
  double SoftChain(const std::deque<ChainScan>& chain, const core::Pose2& move,
                   const std::vector<float>& table) const;
  // A pattern search maximizing `score` from `pose`, its steps halved down to min_xy and
  // min_theta.
  template <typename Score>
  core::Pose2 Climb(core::Pose2 pose, double step_xy, double step_theta, double min_xy,
                    double min_theta, Score score) const;

  const grid::Map& map_;
  const DistanceField& field_;
  double fit_distance_;
  std::vector<float> blurred_;         // exp(-d^2 / (2 kBlur^2)) per cell
  std::vector<float> sharp_;           // the same with kSharp
  std::vector<core::Vec2> positions_;  // the coarse grid's free positions
};

}  // namespace autonav::localize
