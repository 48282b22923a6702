// SPDX-License-Identifier: MIT
#include "autonav/slam/known_poses.h"

#include "autonav/core/time_match.h"

namespace autonav::slam {

PosedScans PairWithKnownPoses(const std::vector<core::LaserScan>& scans,
                              const core::Trajectory& trajectory, double max_dt,
                              const SlamOptions& options) {
  PosedScans out;
  // Nearest in time, whatever the order; on equal times in sequence (some Radish logs carry one
  // time for all their scans).
  std::vector<double> times;
  times.reserve(scans.size());
  for (const core::LaserScan& scan : scans) times.push_back(scan.t);
  const std::vector<int> match = core::MatchTimes(times, trajectory.poses, max_dt);
  for (size_t k = 0; k < scans.size(); ++k) {
    const core::LaserScan& scan = scans[k];
    if (match[k] < 0) {
      ++out.unmatched;
      continue;
    }
    const core::TimedPose* best = &trajectory.poses[match[k]];
    RangeData data = ScanToRangeData(scan, options.range);
    data.returns = VoxelFilter(data.returns, options.voxel_size);
    data.fill = {};  // the final map counts beams
    out.data.push_back(std::move(data));
    out.poses.push_back({best->x, best->y, best->theta});
    out.times.push_back(scan.t);
  }
  return out;
}

}  // namespace autonav::slam
