// SPDX-License-Identifier: MIT
#pragma once

#include <map>
#include <memory>
#include <vector>

#include "autonav/core/pose2.h"
#include "autonav/slam/branch_and_bound_matcher.h"
#include "autonav/slam/pose_graph_optimizer.h"
#include "autonav/slam/scan_refiner.h"
#include "autonav/slam/submaps.h"

namespace autonav::slam {

struct PoseGraphOptions {
  // How much the local SLAM result is trusted: scan-in-submap poses and node-to-node motion.
  double intra_sigma_translation = 0.05, intra_sigma_rotation = 0.02;
  double odometry_sigma_translation = 0.05, odometry_sigma_rotation = 0.02;
  // Loop closures: accurate when right, hence small sigmas, and behind a Huber loss.
  double loop_sigma_translation = 0.02, loop_sigma_rotation = 0.01;
  OptimizerOptions optimizer{1, 50, 1e-6};
  BranchAndBoundOptions search;         // the loop-closure search window and pyramid depth
  double max_constraint_distance = 15;  // metres between a node and a submap's origin
  double min_score = 0.55;              // to accept a loop-closure match
  double sampling_ratio = 0.3;          // share of (node, submap) pairs tried
  RefineOptions refine{1, 1, 1, 30};    // sub-cell refinement of a loop-closure match
  int optimize_every = 30;              // nodes between optimisations
  // The dense pass at the end: once the graph is consistent, every node is matched against every
  // nearby finished submap in a small window, which needs a lower score to be safe and averages
  // out the error of single matches.
  BranchAndBoundOptions dense_search{1.0, 0.1745, 0.004, 5};
  double dense_min_score = 0.5;
  double outlier_threshold = 8;  // whitened error that marks a loop closure wrong
};

struct PoseGraphNode {
  double t = 0;
  core::Pose2 local;
  core::Pose2 global;
  std::vector<core::Vec2> points;  // filtered echoes for loop closure, robot frame
  std::vector<int> submaps;        // submaps it was inserted into
};

struct Constraint {
  enum class Kind { kIntra, kLoop };
  Kind kind = Kind::kIntra;
  int submap = 0;
  int node = 0;
  core::Pose2 relative;  // the node's pose in the submap's frame
  double score = 0;
  bool removed = false;  // a loop closure found inconsistent by the optimisation
};

struct PoseGraphCounts {
  long long searches = 0;        // loop-closure matches tried
  long long dense_accepted = 0;  // of `accepted`, found by the dense pass
  long long accepted = 0;        // scored at least min_score
  long long rejected = 0;        // scored below
  long long removed = 0;         // accepted, then dropped as outliers after optimisation
  long long optimizations = 0;
  double search_seconds = 0;
  double optimize_seconds = 0;
  double precompute_seconds = 0;
};

// Cartographer's global SLAM: the sparse pose graph of scan nodes and submaps, with intra-submap
// constraints from local SLAM, loop closures from branch-and-bound matching of nodes against
// finished submaps, and robust optimisation every few nodes and at the end.
class PoseGraph {
 public:
  PoseGraph(const PoseGraphOptions& options, const ActiveSubmaps& submaps);

  // A new node from local SLAM (after the motion filter).
  void AddNode(double t, const core::Pose2& local, std::vector<core::Vec2> points,
               const std::vector<int>& submaps);
  // To be called after AddNode when submaps were finished by that insertion.
  void SubmapsFinished(const std::vector<int>& ids);
  // The dense pass (see PoseGraphOptions::dense_search).
  void DenseSearch();
  // Adds a constraint directly (tests inject false loop closures this way).
  void AddConstraint(const Constraint& constraint) { constraints_.push_back(constraint); }
  // Optimises (with outlier removal) now.
  // Loop closures that stay far off after optimisation are removed only when `remove_outliers`
  // (at the end): early in a loop, true closures are far off too, before the graph has bent.
  void Optimize(int max_iterations, bool remove_outliers);

  const std::vector<PoseGraphNode>& nodes() const { return nodes_; }
  const std::vector<Constraint>& constraints() const { return constraints_; }
  const PoseGraphCounts& counts() const { return counts_; }
  // The optimised global pose of a submap (grown on first sight from the local→global estimate).
  core::Pose2 SubmapGlobal(int id) const { return submap_global_.at(id); }
  // Where a local-SLAM pose is in the global frame, by the newest submap's correction.
  core::Pose2 LocalToGlobal(const core::Pose2& local) const {
    return core::Compose(local_to_global_, local);
  }

 private:
  void SearchLoop(int node, int submap, const BranchAndBoundOptions& window, double min_score);
  bool Sampled();
  std::vector<PoseEdge> Edges(int submap_count) const;
  void RemoveOutliers(const std::vector<core::Pose2>& poses, int submap_count);

  PoseGraphOptions options_;
  const ActiveSubmaps& submaps_;
  std::vector<PoseGraphNode> nodes_;
  std::vector<Constraint> constraints_;
  std::map<int, core::Pose2> submap_global_;
  std::map<int, std::unique_ptr<PrecomputationStack>> stacks_;
  core::Pose2 local_to_global_;
  double sample_accumulator_ = 0;
  int nodes_since_optimization_ = 0;
  PoseGraphCounts counts_;
};

}  // namespace autonav::slam
