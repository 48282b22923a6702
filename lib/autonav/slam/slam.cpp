// SPDX-License-Identifier: MIT
#include "autonav/slam/slam.h"

#include <chrono>
#include <cmath>

#include "autonav/core/stopwatch.h"

namespace autonav::slam {
using core::SecondsSince;

namespace {

SlamOptions SharedSurfaceOptions(SlamOptions options) {
  options.local.surface_refine = options.surface;
  options.global.surface_refine = options.surface;
  options.refinement.surface_refine = options.surface;
  options.global.threads = options.refinement.threads = options.check.threads = options.threads;
  return options;
}

}  // namespace

Slam::Slam(const SlamOptions& options)
    : options_(SharedSurfaceOptions(options)), local_(std::make_unique<LocalSlam>(options_.local)) {
  graph_ = std::make_unique<PoseGraph>(options_.global, local_->submaps());
}

void Slam::AddScan(const core::LaserScan& scan) {
  auto start = std::chrono::steady_clock::now();
  RangeData data = ScanToRangeData(scan, options_.range);
  data.returns = VoxelFilter(data.returns, options_.voxel_size);
  std::vector<core::Vec2> match_points =
      AdaptiveVoxelFilter(data.returns, options_.matching_filter);
  filter_seconds_ += SecondsSince(start);

  LocalResult local = local_->Add(scan, data, match_points);
  matched_ += local.matched ? 1 : 0;
  int node = scans_.empty() ? -1 : scans_.back().node;
  if (local.inserted) {
    graph_->AddNode(scan.t, local.pose, AdaptiveVoxelFilter(data.returns, options_.loop_filter),
                    local.submaps);
    graph_->SubmapsFinished(local_->submaps().just_finished());
    // For the submaps only (the final map counts beams): freed, not just emptied.
    std::vector<core::Vec2>().swap(data.fill);
    data.returns.shrink_to_fit();
    data.misses.shrink_to_fit();
    node_data_.push_back(std::move(data));
    node = static_cast<int>(node_data_.size()) - 1;
  }
  scans_.push_back({scan.t, local.pose, node, scan.robot_pose});
}

void Slam::Finish() {
  local_->Finish();
  graph_->SubmapsFinished(local_->submaps().just_finished());
  graph_->Optimize(options_.final_iterations, true);
  // Each dense round finds closures the last one could not reach, now that the graph fits better.
  for (int round = 0; round < options_.dense_pass; ++round) {
    graph_->DenseSearch();
    graph_->Optimize(options_.final_iterations, true);
  }
  // Nothing is matched against the submaps any more.
  graph_->ReleaseSearchData();
  local_->ReleaseSubmapData();
  auto start = std::chrono::steady_clock::now();
  std::vector<core::Pose2> local;
  for (const PoseGraphNode& n : graph_->nodes()) {
    refined_.push_back(n.global);
    local.push_back(n.local);
  }
  RefineAgainstMap(node_data_, local, options_.refinement, &refined_);
  refine_seconds_ = SecondsSince(start);
  start = std::chrono::steady_clock::now();
  std::vector<double> travel;
  for (size_t k = 0; k < local.size(); ++k)
    travel.push_back(k == 0 ? 0.0
                            : travel.back() + std::hypot(local[k].x - local[k - 1].x,
                                                         local[k].y - local[k - 1].y));
  check_ = CheckRevisits(node_data_, refined_, travel, options_.check);
  check_.unsure_matches = local_->unsure_matches();
  check_.matched = matched_;
  if (!options_.local.no_odometry) {
    const core::Trajectory trajectory = Trajectory();
    std::vector<double> times;
    std::vector<core::Pose2> odometry, poses;
    for (size_t k = 0; k < scans_.size(); ++k) {
      const auto& p = trajectory.poses[k];
      times.push_back(scans_[k].t);
      odometry.push_back(scans_[k].odometry);
      poses.push_back({p.x, p.y, p.theta});
    }
    CompareWithOdometry(times, odometry, poses, options_.check, &check_);
  }
  check_seconds_ = SecondsSince(start);
}

core::Trajectory Slam::Trajectory() const {
  core::Trajectory trajectory;
  const auto& nodes = graph_->nodes();
  for (const ScanRecord& s : scans_) {
    core::Pose2 pose = s.local;
    if (s.node >= 0) {
      const PoseGraphNode& n = nodes[s.node];
      const core::Pose2& global =
          s.node < static_cast<int>(refined_.size()) ? refined_[s.node] : n.global;
      pose = core::Compose(global, core::Between(n.local, s.local));
    }
    trajectory.poses.push_back({s.t, pose.x, pose.y, pose.theta});
  }
  return trajectory;
}

grid::Map Slam::BuildMap() const { return slam::BuildMap(node_data_, refined_, options_.map); }

void Slam::FillStats(core::Stats* stats) const {
  const PoseGraphCounts& c = graph_->counts();
  stats->Set("scans", static_cast<long long>(scans_.size()));
  stats->Set("scans_matched", matched_);
  stats->Set("local_poor_matches", local_->poor_matches());
  stats->Set("local_widened_matches", local_->widened_matches());
  stats->Set("nodes", static_cast<long long>(graph_->nodes().size()));
  stats->Set("submaps", static_cast<long long>(local_->submaps().all().size()));
  stats->Set("loop_searches", c.searches);
  stats->Set("loop_closures_accepted", c.accepted);
  stats->Set("loop_closures_rejected", c.rejected);
  stats->Set("loop_closures_gated", c.gated);
  stats->Set("loop_closures_at_edge", c.at_edge);
  stats->Set("loop_closures_verified", c.verified);
  stats->Set("loop_closures_dense", c.dense_accepted);
  stats->Set("loop_closures_removed", c.removed);
  stats->Set("optimizations", c.optimizations);
  stats->Set("seconds_filter", filter_seconds_);
  stats->Set("seconds_local_match", local_->match_seconds());
  stats->Set("seconds_insert", local_->insert_seconds());
  stats->Set("seconds_precompute", graph_->stacks().build_seconds());
  stats->Set("precomputed_stacks", graph_->stacks().builds());
  stats->Set("seconds_loop_search", c.search_seconds);
  stats->Set("seconds_optimize", c.optimize_seconds);
  stats->Set("seconds_map_refinement", refine_seconds_);
  stats->Set("seconds_check", check_seconds_);
  check_.AddTo(stats);
}

}  // namespace autonav::slam
