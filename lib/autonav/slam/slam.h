// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <vector>

#include "autonav/core/laser_scan.h"
#include "autonav/core/stats.h"
#include "autonav/core/trajectory.h"
#include "autonav/grid/map.h"
#include "autonav/slam/local_slam.h"
#include "autonav/slam/map_builder.h"
#include "autonav/slam/map_refinement.h"
#include "autonav/slam/pose_graph.h"
#include "autonav/slam/range_data.h"
#include "autonav/slam/self_check.h"

namespace autonav::slam {

struct SlamOptions {
  RangeOptions range;
  double voxel_size = 0.025;  // points kept for insertion (and the final map)
  AdaptiveVoxelOptions matching_filter{0.5, 200, 50};
  // Loop closure uses echoes up to 20 m: farther ones move most under a small heading error and
  // fall where a small submap has no walls, which lowers the score of true matches.
  AdaptiveVoxelOptions loop_filter{0.9, 100, 20};
  LocalSlamOptions local;
  PoseGraphOptions global;
  int final_iterations = 200;
  int dense_pass = 2;  // rounds of the dense pass of PoseGraphOptions::dense_search at the end
  MapRefinementOptions refinement;
  MapOptions map;
  // The point-to-line matcher's values, for every stage that uses it (local, loop, refinement).
  SurfaceRefineOptions surface;
  SelfCheckOptions check;
  // Threads for the loop-closure searches, the map refinement and the check (0: one per hardware
  // thread). The result is the same for any count.
  int threads = 0;
};

// The whole SLAM run: local SLAM per scan, global SLAM per inserted node, a final optimisation,
// and the final map from every node at its optimised pose. Scans must come in time order.
class Slam {
 public:
  explicit Slam(const SlamOptions& options);

  void AddScan(const core::LaserScan& scan);
  // The final loop-closure search against the last submaps and the final optimisation.
  void Finish();

  // One pose per scan given: nodes at their optimised poses, filtered-out scans by their local
  // motion from the node before them.
  core::Trajectory Trajectory() const;
  grid::Map BuildMap() const;

  PoseGraph& pose_graph() { return *graph_; }
  const PoseGraph& pose_graph() const { return *graph_; }
  size_t scan_count() const { return scans_.size(); }
  // Counts and per-stage timings for --stats.
  void FillStats(core::Stats* stats) const;
  // The check of the result against itself (after Finish).
  const SelfCheck& check() const { return check_; }

 private:
  struct ScanRecord {
    double t;
    core::Pose2 local;
    int node;  // the node at or before this scan, -1 before the first
    core::Pose2 odometry;
  };

  SlamOptions options_;
  std::unique_ptr<LocalSlam> local_;
  std::unique_ptr<PoseGraph> graph_;
  std::vector<ScanRecord> scans_;
  std::vector<RangeData> node_data_;
  std::vector<core::Pose2> refined_;  // node poses after the map refinement  // robot-frame range
                                      // data of each node, for the final map
  long long matched_ = 0;
  double filter_seconds_ = 0;
  double refine_seconds_ = 0;
  double check_seconds_ = 0;
  SelfCheck check_;
};

}  // namespace autonav::slam
