// SPDX-License-Identifier: MIT
#include "autonav/sim/pure_pursuit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "autonav/core/error.h"

namespace autonav::sim {

void PursuitOptions::Validate() const {
  if (!(lookahead > 0)) throw core::UsageError("--lookahead must be positive");
  if (!(tolerance > 0)) throw core::UsageError("--tolerance must be positive");
  if (!(turn_in_place > 0)) throw core::UsageError("turn_in_place must be positive");
  if (!(turn_gain > 0 && decel > 0)) throw core::UsageError("turn_gain and decel must be > 0");
  if (!(corner > 0)) throw core::UsageError("--corner must be positive");
}

PurePursuit::PurePursuit(const PursuitOptions& options, double max_speed, double max_turn)
    : options_(options), max_speed_(max_speed), max_turn_(max_turn) {
  options_.Validate();
}

void PurePursuit::SetPath(std::vector<core::Vec2> path) {
  path_ = std::move(path);
  cumulative_.assign(path_.size(), 0.0);
  for (size_t k = 1; k < path_.size(); ++k) {
    cumulative_[k] = cumulative_[k - 1] + core::Distance(path_[k - 1], path_[k]);
  }
  corners_.clear();
  const double half = options_.lookahead / 2;
  for (size_t k = 1; k + 1 < path_.size(); ++k) {
    core::Vec2 in = path_[k] - PointAt(cumulative_[k] - half);
    core::Vec2 out = PointAt(cumulative_[k] + half) - path_[k];
    double turn = std::atan2(in.x * out.y - in.y * out.x, core::Dot(in, out));
    // Way-points within half a lookahead of a corner belong to the same turn.
    if (std::abs(turn) > options_.corner &&
        (corners_.empty() || cumulative_[k] - cumulative_[corners_.back()] > half)) {
      corners_.push_back(k);
    }
  }
  next_corner_ = 0;
  segment_ = 0;
  progress_ = 0;
  deviation_ = 0;
  arrived_ = false;
}

void PurePursuit::Project(core::Vec2 p) {
  // Look at the segments from the current one up to a little beyond the lookahead distance.
  const double horizon = progress_ + 2 * options_.lookahead + 0.5;
  double best = std::numeric_limits<double>::infinity(), best_s = progress_;
  size_t best_segment = segment_;
  for (size_t k = segment_; k + 1 < path_.size() && cumulative_[k] <= horizon; ++k) {
    core::Vec2 a = path_[k], d = path_[k + 1] - a;
    double len2 = core::Dot(d, d);
    double u = len2 > 0 ? std::clamp(core::Dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
    double dist = core::Distance(p, a + u * d);
    if (dist < best) {
      best = dist;
      best_s = cumulative_[k] + u * std::sqrt(len2);
      best_segment = k;
    }
  }
  if (path_.size() == 1) best = core::Distance(p, path_[0]);
  deviation_ = best;
  if (best_s >= progress_) {
    progress_ = best_s;
    segment_ = best_segment;
  }
}

core::Vec2 PurePursuit::PointAt(double s) const {
  if (s >= length()) return path_.back();
  if (s <= 0) return path_.front();
  size_t k = static_cast<size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), s) -
                                 cumulative_.begin());
  k = std::clamp<size_t>(k, 1, path_.size() - 1);
  double len = cumulative_[k] - cumulative_[k - 1];
  double u = len > 0 ? (s - cumulative_[k - 1]) / len : 0.0;
  return path_[k - 1] + u * (path_[k] - path_[k - 1]);
}

double PurePursuit::Horizon(core::Vec2 p) {
  const double reach = std::min(0.03, options_.tolerance);  // this near, a corner is reached
  while (next_corner_ < corners_.size()) {
    const size_t k = corners_[next_corner_];
    if (progress_ < cumulative_[k] - reach && core::Distance(p, path_[k]) > reach) {
      return cumulative_[k];
    }
    ++next_corner_;
  }
  return length();
}

Velocity PurePursuit::Control(const core::Pose2& pose) {
  if (path_.empty() || arrived_) return {};
  const core::Vec2 p = pose.position();
  Project(p);
  const double to_goal = core::Distance(p, path_.back());
  if (to_goal <= options_.tolerance && progress_ >= length() - options_.lookahead) {
    arrived_ = true;
    return {};
  }
  const double horizon = Horizon(p);
  const core::Vec2 local =
      core::Inverse(pose).Apply(PointAt(std::min(progress_ + options_.lookahead, horizon)));
  const double alpha = std::atan2(local.y, local.x);
  if (std::abs(alpha) > options_.turn_in_place) {
    return {0, std::clamp(options_.turn_gain * alpha, -max_turn_, max_turn_)};
  }
  const double d2 = core::Dot(local, local);
  const double curvature = d2 > 0 ? 2 * local.y / d2 : 0.0;
  const double stop = horizon < length() ? horizon - progress_ : to_goal;  // where it stops
  double v = std::min(max_speed_, std::sqrt(2 * options_.decel * stop) + 0.05);
  if (curvature != 0) v = std::min(v, max_turn_ / std::abs(curvature));
  return {v, v * curvature};
}

}  // namespace autonav::sim
