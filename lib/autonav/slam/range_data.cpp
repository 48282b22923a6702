// SPDX-License-Identifier: MIT
#include "autonav/slam/range_data.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

namespace autonav::slam {

RangeData ScanToRangeData(const core::LaserScan& scan, const RangeOptions& options) {
  core::Pose2 laser =
      scan.has_pose ? core::Between(scan.robot_pose, scan.laser_pose) : core::Pose2{};
  RangeData data;
  data.origin = laser.position();
  const double max_range = std::min(options.max_range, scan.max_range - 1e-6);
  const size_t n = scan.ranges.size();
  // Per beam: an echo (1), no echo (0), or nothing usable (-1: too close or not finite).
  std::vector<int> kind(n);
  for (size_t k = 0; k < n; ++k) {
    const double r = scan.ranges[k];
    kind[k] = !std::isfinite(r) || r < options.min_range ? -1 : r < max_range ? 1 : 0;
  }
  // Runs of misses bracketed by echoes, no longer than dropout_run, are dropouts.
  for (size_t k = 0; options.dropout_run > 0 && k < n;) {
    if (kind[k] != 0) {
      ++k;
      continue;
    }
    size_t end = k;
    while (end < n && kind[end] == 0) ++end;
    if (k > 0 && end < n && kind[k - 1] == 1 && kind[end] == 1 &&
        end - k <= static_cast<size_t>(options.dropout_run))
      for (size_t m = k; m < end; ++m) kind[m] = -1;
    k = end;
  }
  core::Vec2 previous;
  for (size_t k = 0; k < n; ++k) {
    if (kind[k] < 0) continue;
    const bool echo = kind[k] == 1;
    const double length = echo ? scan.ranges[k] : options.missing_ray_length;
    const double a = scan.BeamAngle(k);
    core::Vec2 p = laser.Apply({length * std::cos(a), length * std::sin(a)});
    (echo ? data.returns : data.misses).push_back(p);
    if (echo && k > 0 && kind[k - 1] == 1 && options.fill_gap > 0 && options.fill_step > 0) {
      const double gap = std::hypot(p.x - previous.x, p.y - previous.y);
      const int steps = static_cast<int>(gap / options.fill_step);
      if (gap <= options.fill_gap)
        for (int s = 1; s < steps; ++s) {
          const double f = static_cast<double>(s) / steps;
          data.fill.push_back(
              {previous.x + f * (p.x - previous.x), previous.y + f * (p.y - previous.y)});
        }
    }
    if (echo) previous = p;
  }
  return data;
}

std::vector<core::Vec2> Transform(const std::vector<core::Vec2>& points, const core::Pose2& pose) {
  std::vector<core::Vec2> out;
  out.reserve(points.size());
  for (const core::Vec2& p : points) out.push_back(pose.Apply(p));
  return out;
}

RangeData Transform(const RangeData& data, const core::Pose2& pose) {
  return {pose.Apply(data.origin), Transform(data.returns, pose), Transform(data.misses, pose),
          Transform(data.fill, pose)};
}

std::vector<core::Vec2> VoxelFilter(const std::vector<core::Vec2>& points, double size) {
  std::unordered_set<uint64_t> seen;
  std::vector<core::Vec2> kept;
  for (const core::Vec2& p : points) {
    auto ix = static_cast<int32_t>(std::floor(p.x / size));
    auto iy = static_cast<int32_t>(std::floor(p.y / size));
    uint64_t key =
        (static_cast<uint64_t>(static_cast<uint32_t>(ix)) << 32) | static_cast<uint32_t>(iy);
    if (seen.insert(key).second) kept.push_back(p);
  }
  return kept;
}

std::vector<core::Vec2> AdaptiveVoxelFilter(const std::vector<core::Vec2>& points,
                                            const AdaptiveVoxelOptions& options) {
  std::vector<core::Vec2> near;
  for (const core::Vec2& p : points)
    if (std::hypot(p.x, p.y) <= options.max_range) near.push_back(p);
  if (static_cast<int>(near.size()) <= options.min_points) return near;
  std::vector<core::Vec2> result = VoxelFilter(near, options.max_length);
  if (static_cast<int>(result.size()) >= options.min_points) return result;
  // Bisect between a size that keeps enough points (low) and one that keeps too few (high).
  double low = options.max_length / 64, high = options.max_length;
  result = VoxelFilter(near, low);
  if (static_cast<int>(result.size()) < options.min_points) return near;
  for (int step = 0; step < 8 && high / low > 1.1; ++step) {
    double mid = std::sqrt(low * high);
    std::vector<core::Vec2> candidate = VoxelFilter(near, mid);
    if (static_cast<int>(candidate.size()) >= options.min_points) {
      low = mid;
      result = std::move(candidate);
    } else {
      high = mid;
    }
  }
  return result;
}

}  // namespace autonav::slam
