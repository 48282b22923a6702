// SPDX-License-Identifier: MIT
#include "autonav/slam/run.h"

#include <chrono>

#include "autonav/core/error.h"
#include "autonav/slam/known_poses.h"

namespace autonav::slam {

void AppendRun(std::vector<core::LaserScan>* scans, std::vector<core::LaserScan> more) {
  if (!scans->empty() && !more.empty()) {
    // Odometry of `more` re-expressed so its first pose is the last pose of the scans so far.
    const core::Pose2 shift =
        core::Compose(scans->back().robot_pose, core::Inverse(more.front().robot_pose));
    for (core::LaserScan& s : more) {
      s.robot_pose = core::Compose(shift, s.robot_pose);
      s.laser_pose = core::Compose(shift, s.laser_pose);
    }
  }
  for (core::LaserScan& s : more) scans->push_back(std::move(s));
}

SlamResult MapWithKnownPoses(const std::vector<core::LaserScan>& scans,
                             const core::Trajectory& known, const std::string& known_source,
                             double max_dt, const SlamOptions& options) {
  PosedScans posed = PairWithKnownPoses(scans, known, max_dt, options);
  if (posed.poses.empty())
    throw core::InputError(known_source, 0, "no pose within --max-dt of any scan");
  SlamResult result;
  result.map = BuildMap(posed.data, posed.poses, options.map);
  result.unmatched_scans = posed.unmatched;
  for (size_t k = 0; k < posed.poses.size(); ++k)
    result.trajectory.poses.push_back(
        {posed.times[k], posed.poses[k].x, posed.poses[k].y, posed.poses[k].theta});
  result.stats.Set("scans", static_cast<long long>(posed.poses.size()));
  result.stats.Set("scans_unmatched", posed.unmatched);
  return result;
}

bool HasNoOdometry(const std::vector<core::LaserScan>& scans) {
  if (scans.size() < 2) return false;
  const core::Pose2& first = scans.front().robot_pose;
  for (const core::LaserScan& s : scans)
    if (s.has_pose && (s.robot_pose.x != first.x || s.robot_pose.y != first.y ||
                       s.robot_pose.theta != first.theta))
      return false;
  return true;
}

SlamResult RunSlam(const std::vector<core::LaserScan>& scans, const SlamOptions& options,
                   const std::function<void(size_t, size_t)>& progress) {
  auto start = std::chrono::steady_clock::now();
  const bool no_odometry = HasNoOdometry(scans);
  SlamOptions used = options;
  used.local.no_odometry = used.local.no_odometry || no_odometry;
  Slam slam(used);
  for (size_t k = 0; k < scans.size(); ++k) {
    slam.AddScan(scans[k]);
    if (progress && (k % 10 == 0 || k + 1 == scans.size())) progress(k + 1, scans.size());
  }
  slam.Finish();
  auto mapped = std::chrono::steady_clock::now();
  SlamResult result{slam.BuildMap(),        slam.Trajectory(), {}, 0,
                    used.local.no_odometry, slam.check()};
  slam.FillStats(&result.stats);
  result.stats.Set("odometry", std::string(result.no_odometry ? "none" : "log"));
  auto end = std::chrono::steady_clock::now();
  result.stats.Set("seconds_map", std::chrono::duration<double>(end - mapped).count());
  result.stats.Set("seconds_total", std::chrono::duration<double>(end - start).count());
  return result;
}

}  // namespace autonav::slam
