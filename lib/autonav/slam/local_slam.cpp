// SPDX-License-Identifier: MIT
#include "autonav/slam/local_slam.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "autonav/core/stopwatch.h"

namespace autonav::slam {
using core::SecondsSince;

LocalSlam::LocalSlam(const LocalSlamOptions& options)
    : options_(options),
      inserter_(options.hit_probability, options.miss_probability, options.miss_margin),
      submaps_(options.scans_per_submap, options.resolution, options.field_sigma, inserter_) {}

core::Pose2 LocalSlam::Match(const core::Pose2& prediction, const core::Pose2& motion,
                             const std::vector<core::Vec2>& points, LocalResult* result) {
  CorrelativeOptions csm = options_.correlative;
  csm.linear_window =
      std::min(options_.max_linear_window,
               csm.linear_window + options_.window_growth_linear * std::hypot(motion.x, motion.y));
  csm.angular_window =
      std::min(options_.max_angular_window,
               csm.angular_window + options_.window_growth_angular * std::abs(motion.theta));
  if (options_.no_odometry) {
    const double st = options_.no_odometry_sigma_translation;
    const double sr = options_.no_odometry_sigma_rotation;
    csm.linear_window = options_.no_odometry_linear_window;
    csm.angular_window = options_.no_odometry_angular_window;
    csm.translation_cost = 1 / (2 * st * st);
    csm.rotation_cost = 1 / (2 * sr * sr);
  }
  const Submap& submap = *submaps_.matching();
  ScanMatch coarse = MatchField(*submap.field, points, prediction, csm, options_.coarse_candidates);
  const double usual = UsualScore();
  bool poor = options_.poor_match_ratio > 0 && usual > 0 &&
              coarse.score < options_.poor_match_ratio * usual;
  if (poor) {
    ++poor_;
    CorrelativeOptions wide = csm;
    wide.linear_window = std::max(csm.linear_window, options_.max_linear_window);
    wide.angular_window = std::max(csm.angular_window, options_.max_angular_window);
    wide.translation_cost /= 4;
    wide.rotation_cost /= 4;
    const ScanMatch wider =
        MatchField(*submap.field, points, prediction, wide, options_.coarse_candidates);
    // Taken only when it fits as scans usually do here: in a wide window, a merely better
    // match of a scan that fits nowhere well is as likely a look-alike place.
    if (wider.score > options_.better_match_ratio * coarse.score &&
        wider.score >= options_.widened_match_ratio * usual) {
      coarse = wider;
      ++widened_;
    }
    poor = coarse.score < options_.poor_match_ratio * usual;
  }
  if (coarse.at_window_edge) {
    // The best pose may lie beyond the window: look twice as far, and if the match is on that
    // border too, trust the prediction rather than a match that is no evidence.
    CorrelativeOptions wider = csm;
    wider.linear_window *= 2;
    wider.angular_window *= 2;
    coarse = MatchField(*submap.field, points, prediction, wider, options_.coarse_candidates);
    if (coarse.at_window_edge) {
      result->unsure = true;
      ++unsure_;
      result->matched = true;
      return prediction;
    }
  }
  Refinement fine{coarse.pose};
  if (options_.surface != 0) {
    PolishGridMatch(submap.surface, points, options_.surface_refine, &fine);
    const core::Pose2 moved = core::Between(coarse.pose, fine.pose);
    if (std::hypot(moved.x, moved.y) > options_.polish_max_shift ||
        std::abs(moved.theta) > options_.polish_max_turn)
      fine.pose = coarse.pose;
  }
  result->score = coarse.score;
  result->matched = true;
  if (poor) {
    result->unsure = true;
    ++unsure_;
  } else {
    recent_scores_.push_back(coarse.score);
    if (static_cast<int>(recent_scores_.size()) > options_.usual_score_scans)
      recent_scores_.erase(recent_scores_.begin());
  }
  return fine.pose;
}

double LocalSlam::UsualScore() const {
  if (static_cast<int>(recent_scores_.size()) < options_.usual_score_scans) return 0;
  std::vector<double> sorted = recent_scores_;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  return sorted[sorted.size() / 2];
}

bool LocalSlam::PassesMotionFilter(double t, const core::Pose2& pose) const {
  if (!inserted_any_) return true;
  const MotionFilterOptions& f = options_.motion_filter;
  core::Pose2 d = core::Between(last_inserted_pose_, pose);
  return t - last_inserted_t_ > f.max_time || std::hypot(d.x, d.y) > f.max_distance ||
         std::abs(d.theta) > f.max_angle;
}

LocalResult LocalSlam::Add(const core::LaserScan& scan, const RangeData& data,
                           const std::vector<core::Vec2>& match_points) {
  LocalResult result;
  const core::Pose2 odometry = scan.robot_pose;
  // The first scan anchors the local frame at its odometry pose, so a log whose odometry starts at
  // the true pose gives a map in the world frame.
  core::Pose2 motion = started_ ? core::Between(last_odometry_, odometry) : core::Pose2{};
  if (options_.no_odometry) motion = last_motion_;  // constant velocity
  core::Pose2 prediction = started_ ? core::Compose(last_pose_, motion) : odometry;
  auto start = std::chrono::steady_clock::now();
  result.pose = prediction;
  if (submaps_.matching() != nullptr &&
      static_cast<int>(match_points.size()) >= options_.min_match_points) {
    result.pose = Match(prediction, motion, match_points, &result);
  }
  match_seconds_ += SecondsSince(start);
  if (started_) last_motion_ = core::Between(last_pose_, result.pose);
  started_ = true;
  last_odometry_ = odometry;
  last_pose_ = result.pose;
  if (!PassesMotionFilter(scan.t, result.pose)) return result;
  start = std::chrono::steady_clock::now();
  result.inserted = true;
  result.submaps = submaps_.Insert(Transform(data, result.pose));
  inserted_any_ = true;
  last_inserted_t_ = scan.t;
  last_inserted_pose_ = result.pose;
  insert_seconds_ += SecondsSince(start);
  return result;
}

}  // namespace autonav::slam
