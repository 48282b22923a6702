// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "autonav/core/laser_scan.h"
#include "autonav/core/pose2.h"
#include "autonav/slam/correlative_matcher.h"
#include "autonav/slam/range_data.h"
#include "autonav/slam/range_inserter.h"
#include "autonav/slam/scan_refiner.h"
#include "autonav/slam/submaps.h"

namespace autonav::slam {

// Cartographer's motion filter: a scan is inserted only when the robot moved or turned enough, or
// enough time passed, since the last inserted one — a standing robot does not spam the map.
struct MotionFilterOptions {
  double max_time = 5;        // seconds
  double max_distance = 0.2;  // metres
  double max_angle = 0.0175;  // radians (1°)
};

struct LocalSlamOptions {
  double resolution = 0.05;
  // Fewer scans per submap than Cartographer's 90 and stronger odds: logs are often sparse (the
  // Radish logs have a scan per 0.7 m), and a submap must stay locally consistent and still have
  // walls that stand out after a few scans.
  int scans_per_submap = 15;
  double hit_probability = 0.75;
  double miss_probability = 0.4;
  double miss_margin = 0;  // m: see RangeInserter (off: no net gain measured)
  // The correlative search scores a pose on the submap's likelihood field (LikelihoodField) of
  // this sigma, and weighs it by a broad prior around the odometry prediction.
  double field_sigma = 0.05;  // m
  // The search runs coarse to fine around this many coarse candidates (MatchField; 0: every
  // fine candidate).
  int coarse_candidates = 4;
  CorrelativeOptions correlative{0.1, 0.1, 1 / (2 * 0.3 * 0.3), 1 / (2 * 0.2 * 0.2), 0.004};
  // The search window grows with the odometry motion since the last scan (long gaps, fast turns).
  double window_growth_linear = 0.2;   // metres of window per metre moved
  double window_growth_angular = 0.2;  // radians of window per radian turned
  double max_linear_window = 1.5;
  double max_angular_window = 0.8;
  int surface = 1;  // then polished against the submap's echoes as points (SurfaceModel)
  SurfaceRefineOptions surface_refine;
  // The polish refines a grid match by less than a cell or two; one that moves it farther has
  // matched the scan's points to the wrong lines (a scan that sees little of the submap, turning
  // into a new room) and is dropped.
  double polish_max_shift = 0.1;  // m
  double polish_max_turn = 0.03;  // rad
  MotionFilterOptions motion_filter;
  int min_match_points = 10;  // fewer echoes than this: trust odometry
  // A match that scores below poor_match_ratio of the median of the last scans' scores is a poor
  // one: the odometry may have slipped beyond the window, or the prior held the match to a wrong
  // prediction. It is searched again in the widest window (max_linear_window, max_angular_window)
  // under a prior twice as broad, and the wider match is taken when it scores better_match_ratio
  // times as well and at least widened_match_ratio of the usual score (as well as scans fit
  // here); a match still poor counts as unsure. 0: no gate.
  double poor_match_ratio = 0.5;
  double better_match_ratio = 1.5;
  double widened_match_ratio = 0.8;
  int usual_score_scans = 10;  // the scans whose median score is the usual one
  // A log without odometry (every scan at the same pose) is matched from a constant-velocity
  // prediction (the last matched motion again) in this window, under a broad prior around it.
  bool no_odometry = false;
  double no_odometry_linear_window = 1.5;   // m
  double no_odometry_angular_window = 0.8;  // rad
  double no_odometry_sigma_translation = 1, no_odometry_sigma_rotation = 0.5;
};

// The local pose of one scan and where it went.
struct LocalResult {
  core::Pose2 pose;      // in the local SLAM frame
  double score = 0;      // the correlative match's score (0 when not matched)
  bool matched = false;  // false: odometry only (first scan, too few echoes)
  // The best match lay on the border of its window, and of a window twice as wide: the scan
  // could not say where it belongs, and the odometry prediction was kept.
  bool unsure = false;
  bool inserted = false;     // passed the motion filter
  std::vector<int> submaps;  // submaps it was inserted into
};

// Local SLAM: scan-to-submap matching (correlative search around the odometry prediction, then
// Levenberg–Marquardt refinement) and insertion into the active submaps.
class LocalSlam {
 public:
  explicit LocalSlam(const LocalSlamOptions& options);

  // `scan` supplies the odometry pose and time; `data` is its range data in the robot frame and
  // `match_points` the filtered echoes used for matching.
  LocalResult Add(const core::LaserScan& scan, const RangeData& data,
                  const std::vector<core::Vec2>& match_points);
  void Finish() { submaps_.FinishAll(); }
  // Frees the submaps' grids and echoes: after the last match against them.
  void ReleaseSubmapData() { submaps_.ReleaseData(); }

  const ActiveSubmaps& submaps() const { return submaps_; }
  double match_seconds() const { return match_seconds_; }
  long long unsure_matches() const { return unsure_; }
  // Poor matches (poor_match_ratio) searched again, and those the wider search replaced.
  long long poor_matches() const { return poor_; }
  long long widened_matches() const { return widened_; }
  double insert_seconds() const { return insert_seconds_; }

 private:
  // The median score of the last usual_score_scans matches, 0 before there are that many.
  double UsualScore() const;
  core::Pose2 Match(const core::Pose2& prediction, const core::Pose2& motion,
                    const std::vector<core::Vec2>& points, LocalResult* result);
  bool PassesMotionFilter(double t, const core::Pose2& pose) const;

  LocalSlamOptions options_;
  RangeInserter inserter_;
  ActiveSubmaps submaps_;
  bool started_ = false;
  core::Pose2 last_odometry_;
  core::Pose2 last_pose_;
  core::Pose2 last_motion_;  // between the last two scans' local poses
  bool inserted_any_ = false;
  double last_inserted_t_ = 0;
  core::Pose2 last_inserted_pose_;
  long long unsure_ = 0;
  long long poor_ = 0, widened_ = 0;
  std::vector<double> recent_scores_;  // the last usual_score_scans scores, oldest first
  double match_seconds_ = 0;
  double insert_seconds_ = 0;
};

}  // namespace autonav::slam
