// SPDX-License-Identifier: MIT
#include "autonav/slam/known_poses.h"

#include <algorithm>
#include <cmath>

namespace autonav::slam {

PosedScans PairWithKnownPoses(const std::vector<core::LaserScan>& scans,
                              const core::Trajectory& trajectory, double max_dt,
                              const SlamOptions& options) {
  PosedScans out;
  // Nearest in time, whatever the file order (real logs' timestamps step back now and then).
  std::vector<core::TimedPose> poses = trajectory.poses;
  std::stable_sort(poses.begin(), poses.end(),
                   [](const core::TimedPose& a, const core::TimedPose& b) { return a.t < b.t; });
  for (const core::LaserScan& scan : scans) {
    auto it = std::lower_bound(poses.begin(), poses.end(), scan.t,
                               [](const core::TimedPose& p, double t) { return p.t < t; });
    const core::TimedPose* best = nullptr;
    if (it != poses.end()) best = &*it;
    if (it != poses.begin() && (best == nullptr || scan.t - (it - 1)->t < best->t - scan.t))
      best = &*(it - 1);
    if (best == nullptr || std::abs(best->t - scan.t) > max_dt) {
      ++out.unmatched;
      continue;
    }
    RangeData data = ScanToRangeData(scan, options.range);
    data.returns = VoxelFilter(data.returns, options.voxel_size);
    out.data.push_back(std::move(data));
    out.poses.push_back({best->x, best->y, best->theta});
    out.times.push_back(scan.t);
  }
  return out;
}

}  // namespace autonav::slam
