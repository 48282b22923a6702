// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "autonav/core/geometry.h"
#include "autonav/core/pose2.h"
#include "autonav/slam/scan_refiner.h"

namespace autonav::slam {

// Echoes kept as points (merged per small voxel), for matching finer than a grid cell. A
// probability grid puts every echo at its cell's centre, so a grid match is off by up to half a
// cell per wall, and the offsets of a submap's walls do not cancel: on exact simulated data local
// SLAM's per-scan error was 3.2 mm with the grid alone and is 0.23 mm with this polish
// (docs/slam.md). Here a scan point is matched to the line through the model's points near it.
class SurfaceModel {
 public:
  // `voxel`: points in one voxel of this side are merged (their mean kept); `cell`: the side of
  // the lookup cells (a LocalLine query visits every cell its radius touches).
  explicit SurfaceModel(double voxel = 0.01, double cell = 0.1);

  // `points` seen from `sensor` (the same frame): each voxel remembers from which side it was seen.
  void Add(const std::vector<core::Vec2>& points, core::Vec2 sensor);
  // Takes back points added before (the same coordinates and sensor), e.g. a scan's own echoes
  // before the scan is matched against the rest.
  void Remove(const std::vector<core::Vec2>& points, core::Vec2 sensor);

  // Removes points as Remove does and returns what Restore needs to put the model back bit for
  // bit: every touched lookup cell as it was. Removing and adding the same points again leaves
  // sums that differ in their last bits (floating point), so a model shared by runs that each
  // take out their own scan would answer differently depending on the order of the runs.
  struct Saved;
  Saved Exclude(const std::vector<core::Vec2>& points, core::Vec2 sensor);
  void Restore(Saved saved);
  bool empty() const { return voxels_ == 0; }

  // The line through the model's points within `radius` of q (their mean and unit normal), when
  // there are at least `min_points` voxels and they lie along a line (smallest spread below
  // `max_flatness` of the largest); false at corners, in clutter and in empty space. Only points
  // seen from the side q is seen from (`view`: from q towards its sensor) count: the far face of
  // a thin wall is another surface, and matching a scan of one face to the other pulls the scan
  // through the wall — towards the model's viewpoints.
  bool LocalLine(core::Vec2 q, core::Vec2 view, double radius, int min_points, double max_flatness,
                 core::Vec2* mean, core::Vec2* normal) const;

 private:
  struct Voxel {
    // What a query reads first: the points' mean (kept, so that a query does not divide) and
    // the sum of unit vectors from each point towards its sensor.
    double mean_x, mean_y;
    double view_x, view_y;
    std::int64_t key;
    double sum_x, sum_y;
    int count;
    void UpdateMean() { mean_x = sum_x / count, mean_y = sum_y / count; }
  };

 public:
  struct Saved {
    std::vector<std::pair<std::int64_t, std::vector<Voxel>>> cells;
    long voxels = 0;
  };

 private:
  std::int64_t Key(long i, long j) const;
  std::vector<Voxel>* CellOf(core::Vec2 p, bool create);
  // The voxel of p in its cell, or cell->end().
  std::vector<Voxel>::iterator VoxelOf(core::Vec2 p, std::vector<Voxel>* cell) const;

  double voxel_, cell_;
  long voxels_ = 0;
  std::unordered_map<std::int64_t, std::vector<Voxel>> cells_;
};

// Point-to-line refinement of a scan pose against a surface model (Gauss–Newton, correspondences
// re-found each iteration, Huber weights), with a prior pulling towards `target`: a direction the
// surface does not pin (along a corridor) stays at the prior.
struct SurfaceRefineOptions {
  // Measured on the Radish logs with fresh odometry noise and held-out environment-2 runs
  // (docs/slam.md): 0.1 m / 0.02 m / 0.02 m fits exact data best but is worse on real scans.
  double radius = 0.15;       // m: neighbourhood of a point's line
  int min_points = 4;         // voxels a line needs
  double max_flatness = 0.1;  // smallest over largest spread of a line's points
  double point_sigma = 0.03;  // m: one point's distance to its line
  double huber = 0.05;        // m
  double prior_sigma_translation = 0.05, prior_sigma_rotation = 0.02;
  int max_iterations = 10;
};

// Returns the refined pose; match_hessian is JᵀJ of the point term in the model's frame (σ-scaled).
// Fewer than 10 points with a line: the initial pose, and a zero Hessian.
Refinement RefineToSurface(const SurfaceModel& model, const std::vector<core::Vec2>& points,
                           const core::Pose2& initial, const core::Pose2& target,
                           const SurfaceRefineOptions& options);

// A grid match polished against the model (prior on the grid's pose); left as it is when the
// model has too few lines for the points.
void PolishGridMatch(const SurfaceModel& model, const std::vector<core::Vec2>& points,
                     const SurfaceRefineOptions& options, Refinement* grid_match);

}  // namespace autonav::slam
