// SPDX-License-Identifier: MIT
#include "autonav/slam/map_refinement.h"

#include <algorithm>
#include <optional>

#include "autonav/core/parallel.h"
#include "autonav/slam/map_builder.h"
#include "autonav/slam/pose_graph_optimizer.h"

namespace autonav::slam {

void RefineAgainstMap(const std::vector<RangeData>& scans, const std::vector<core::Pose2>& local,
                      const MapRefinementOptions& options, std::vector<core::Pose2>* poses) {
  const int n = static_cast<int>(poses->size());
  if (n < 2) return;
  MapOptions map;
  map.resolution = options.resolution;
  map.hit_probability = options.hit_probability;
  map.miss_probability = options.miss_probability;
  map.miss_margin = options.miss_margin;
  for (int round = 0; round < options.rounds; ++round) {
    // The map at the current poses: every node's echoes as points, or a probability grid.
    SurfaceModel surface;
    std::vector<std::vector<core::Vec2>> placed;  // each node's echoes and sensor, map frame
    std::vector<core::Vec2> sensors;
    std::optional<ProbabilityGrid> grid;
    if (options.surface != 0) {
      for (int k = 0; k < n; ++k) {
        placed.push_back(Transform(scans[k].returns, (*poses)[k]));
        sensors.push_back((*poses)[k].Apply(scans[k].origin));
        surface.Add(placed.back(), sensors.back());
      }
    } else {
      grid = BuildProbabilityGrid(scans, *poses, map);
    }
    // Each node against the map of every other node: the threads take contiguous runs of nodes,
    // each with its own copy of the model, and take each node's echoes out exactly (Exclude).
    std::vector<core::Pose2> refined(n);
    const int chunks = std::min(n, core::ThreadCount(options.threads));
    std::vector<SurfaceModel> copies;  // one more for each chunk after the first
    if (options.surface != 0)
      for (int c = 1; c < chunks; ++c) copies.push_back(surface);
    core::ParallelFor(chunks, chunks, [&](size_t chunk) {
      SurfaceModel& model = chunk == 0 || copies.empty() ? surface : copies[chunk - 1];
      const int first = static_cast<int>(chunk * n / chunks);
      const int last = static_cast<int>((chunk + 1) * n / chunks);
      for (int k = first; k < last; ++k) {
        const core::Pose2& p = (*poses)[k];
        if (options.surface != 0) {
          SurfaceModel::Saved saved = model.Exclude(placed[k], sensors[k]);
          refined[k] = RefineToSurface(model, scans[k].returns, p, p, options.surface_refine).pose;
          model.Restore(std::move(saved));
        } else {
          refined[k] = RefineScanPose(*grid, scans[k].returns, p, p, options.refine).pose;
        }
      }
    });
    // Variable 0 is the fixed map frame; node k is variable k + 1.
    std::vector<core::Pose2> variables{core::Pose2{}};
    std::vector<PoseEdge> edges;
    for (int k = 0; k < n; ++k) {
      const core::Pose2& p = (*poses)[k];
      variables.push_back(p);
      edges.push_back({0, k + 1, refined[k], options.prior_sigma_translation,
                       options.prior_sigma_rotation, true, std::nullopt});
      if (k > 0)
        edges.push_back({k, k + 1, core::Between(local[k - 1], local[k]),
                         options.motion_sigma_translation, options.motion_sigma_rotation, false,
                         std::nullopt});
    }
    OptimizePoseGraph(&variables, edges, 0, {1, 50, 1e-6});
    for (int k = 0; k < n; ++k) (*poses)[k] = variables[k + 1];
  }
}

}  // namespace autonav::slam
