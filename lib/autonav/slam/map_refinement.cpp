// SPDX-License-Identifier: MIT
#include "autonav/slam/map_refinement.h"

#include <optional>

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
    // Variable 0 is the fixed map frame; node k is variable k + 1.
    std::vector<core::Pose2> variables{core::Pose2{}};
    std::vector<PoseEdge> edges;
    for (int k = 0; k < n; ++k) {
      const core::Pose2& p = (*poses)[k];
      Refinement fine;
      if (options.surface != 0) {
        surface.Remove(placed[k], sensors[k]);
        fine = RefineToSurface(surface, scans[k].returns, p, p, options.surface_refine);
        surface.Add(placed[k], sensors[k]);
      } else {
        fine = RefineScanPose(*grid, scans[k].returns, p, p, options.refine);
      }
      variables.push_back(p);
      edges.push_back({0, k + 1, fine.pose, options.prior_sigma_translation,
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
