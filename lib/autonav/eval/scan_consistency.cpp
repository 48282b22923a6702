// SPDX-License-Identifier: MIT
#include "autonav/eval/scan_consistency.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "autonav/core/error.h"
#include "autonav/slam/known_poses.h"
#include "autonav/slam/map_builder.h"
#include "autonav/slam/scan_refiner.h"

namespace autonav::eval {
namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

double Rms(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}

}  // namespace

ScanConsistency EvaluateScanConsistency(const std::vector<core::LaserScan>& scans,
                                        const core::Trajectory& trajectory,
                                        const ScanConsistencyOptions& options,
                                        const std::string& trajectory_source) {
  // SLAM's own filtering, so the figures are those of the points SLAM maps with.
  const slam::SlamOptions slam_options;
  slam::PosedScans posed =
      slam::PairWithKnownPoses(scans, trajectory, options.max_dt, slam_options);
  ScanConsistency c;
  c.unmatched = static_cast<int>(posed.unmatched);
  const int n = static_cast<int>(posed.poses.size());
  c.poses = n;
  if (n < 2)
    throw core::InputError(trajectory_source, 0,
                           "only " + std::to_string(n) +
                               " scans have a pose within --max-dt; scan consistency needs two");
  slam::MapOptions map;
  map.resolution = options.resolution;
  const slam::RefineOptions refine{1, options.prior_weight, options.prior_weight, 50};
  std::vector<core::Vec2> correction(n);
  std::vector<char> evaluated(n, 0);
  for (int k = 0; k < n; ++k) {
    std::vector<slam::RangeData> near;
    std::vector<core::Pose2> near_poses;
    const core::Pose2& at = posed.poses[k];
    if (options.revisits > 0) {
      const double r2 = options.revisit_radius * options.revisit_radius;
      for (int j = 0; j < n; ++j) {
        const core::Pose2& p = posed.poses[j];
        if (std::abs(j - k) <= options.revisits ||
            (p.x - at.x) * (p.x - at.x) + (p.y - at.y) * (p.y - at.y) > r2)
          continue;
        near.push_back(posed.data[j]);
        near_poses.push_back(p);
      }
      if (static_cast<int>(near.size()) < options.min_revisit_scans) {
        ++c.unrevisited;
        continue;
      }
    } else {
      for (int j = std::max(0, k - options.neighbours);
           j <= std::min(n - 1, k + options.neighbours); ++j) {
        if (j == k) continue;
        near.push_back(posed.data[j]);
        near_poses.push_back(posed.poses[j]);
      }
    }
    const slam::ProbabilityGrid grid = slam::BuildProbabilityGrid(near, near_poses, map);
    const std::vector<core::Vec2> points =
        slam::AdaptiveVoxelFilter(posed.data[k].returns, slam_options.matching_filter);
    const slam::Refinement r = slam::RefineScanPose(grid, points, at, at, refine);
    correction[k] = {r.pose.x - at.x, r.pose.y - at.y};
    evaluated[k] = 1;
    c.corrected.poses.push_back({posed.times[k], r.pose.x, r.pose.y, r.pose.theta});
    c.translation.push_back(std::hypot(correction[k].x, correction[k].y));
    c.rotation.push_back(std::abs(core::NormalizeAngle(r.pose.theta - at.theta)));
  }
  for (int k = 0; k + 1 < n; ++k)
    if (evaluated[k] && evaluated[k + 1])
      c.pair_translation.push_back(
          std::hypot(correction[k + 1].x - correction[k].x, correction[k + 1].y - correction[k].y));
  return c;
}

core::Stats ScanConsistencyStats(const ScanConsistency& c, const ScanConsistencyOptions& options) {
  core::Stats stats;
  stats.Set("poses", static_cast<long long>(c.poses));
  stats.Set("unmatched", static_cast<long long>(c.unmatched));
  if (options.revisits > 0) {
    stats.Set("revisits", static_cast<long long>(options.revisits));
    stats.Set("unrevisited", static_cast<long long>(c.unrevisited));
  } else {
    stats.Set("neighbours", static_cast<long long>(options.neighbours));
  }
  stats.Set("pose_median", Median(c.translation));
  stats.Set("pose_rms", Rms(c.translation));
  stats.Set("pose_max", c.translation.empty()
                            ? std::nan("")
                            : *std::max_element(c.translation.begin(), c.translation.end()));
  stats.Set("rot_rms_deg", Rms(c.rotation) * 180 / std::numbers::pi);
  stats.Set("pair_median", Median(c.pair_translation));
  stats.Set("pair_rms", Rms(c.pair_translation));
  return stats;
}

}  // namespace autonav::eval
