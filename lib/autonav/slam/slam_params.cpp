// SPDX-License-Identifier: MIT
#include "autonav/slam/slam_params.h"

#include <functional>
#include <vector>

#include "autonav/core/error.h"
#include "autonav/core/format.h"

namespace autonav::slam {
namespace {

struct Param {
  const char* name;
  const char* help;
  std::function<double*(SlamOptions*)> field;
  double min, max;
};

const std::vector<Param>& Params() {
  static const std::vector<Param> params = {
      {"max_range", "echoes farther than this are misses (m)",
       [](SlamOptions* o) { return &o->range.max_range; }, 0.1, 1e4},
      {"min_range", "closer readings are dropped (m)",
       [](SlamOptions* o) { return &o->range.min_range; }, 0, 1e4},
      {"missing_ray_length", "free space cleared by a beam without an echo (m)",
       [](SlamOptions* o) { return &o->range.missing_ray_length; }, 0, 1e4},
      {"match_max_range", "farthest echo used for local matching (m)",
       [](SlamOptions* o) { return &o->matching_filter.max_range; }, 0.1, 1e4},
      {"loop_max_range", "farthest echo used for loop closure (m)",
       [](SlamOptions* o) { return &o->loop_filter.max_range; }, 0.1, 1e4},
      {"voxel_size", "voxel filter of the inserted points (m)",
       [](SlamOptions* o) { return &o->voxel_size; }, 1e-4, 10},
      {"hit", "submap hit probability", [](SlamOptions* o) { return &o->local.hit_probability; },
       0.5001, 0.9},
      {"miss", "submap miss probability", [](SlamOptions* o) { return &o->local.miss_probability; },
       0.1, 0.4999},
      {"miss_margin", "submaps and refinement: a beam's misses stop this short of its echo (m)",
       [](SlamOptions* o) { return &o->local.miss_margin; }, 0, 10},
      {"refine_miss_margin", "the same for the final map refinement's grid (m)",
       [](SlamOptions* o) { return &o->refinement.miss_margin; }, 0, 10},
      {"linear_window", "local search window (m)",
       [](SlamOptions* o) { return &o->local.correlative.linear_window; }, 0, 10},
      {"angular_window", "local search window (rad)",
       [](SlamOptions* o) { return &o->local.correlative.angular_window; }, 0, 3.14},
      {"csm_translation_cost",
       "local correlative search: penalty per square metre off the prediction",
       [](SlamOptions* o) { return &o->local.correlative.translation_cost; }, 0, 1e6},
      {"poor_match_ratio",
       "local matching: a score below this share of the usual one is searched again wider (0: no)",
       [](SlamOptions* o) { return &o->local.poor_match_ratio; }, 0, 1},
      {"csm_rotation_cost",
       "local correlative search: penalty per square radian off the prediction",
       [](SlamOptions* o) { return &o->local.correlative.rotation_cost; }, 0, 1e6},
      {"field_sigma", "local matching: spread of the likelihood field around the walls (m)",
       [](SlamOptions* o) { return &o->local.field_sigma; }, 1e-3, 10},
      {"no_odometry_window", "a log without odometry: local search window (m)",
       [](SlamOptions* o) { return &o->local.no_odometry_linear_window; }, 0, 100},
      {"no_odometry_angular_window", "a log without odometry: local search window (rad)",
       [](SlamOptions* o) { return &o->local.no_odometry_angular_window; }, 0, 3.1416},
      {"no_odometry_sigma_t",
       "a log without odometry: prior around the constant-velocity guess (m)",
       [](SlamOptions* o) { return &o->local.no_odometry_sigma_translation; }, 1e-3, 1e6},
      {"no_odometry_sigma_r", "the same for the heading (rad)",
       [](SlamOptions* o) { return &o->local.no_odometry_sigma_rotation; }, 1e-3, 1e6},
      {"polish_max_shift", "local matching: largest move of the point-to-line polish (m)",
       [](SlamOptions* o) { return &o->local.polish_max_shift; }, 0, 100},
      {"polish_max_turn", "local matching: largest turn of the point-to-line polish (rad)",
       [](SlamOptions* o) { return &o->local.polish_max_turn; }, 0, 3.1416},
      {"motion_max_distance", "motion filter distance (m)",
       [](SlamOptions* o) { return &o->local.motion_filter.max_distance; }, 0, 100},
      {"motion_max_angle", "motion filter angle (rad)",
       [](SlamOptions* o) { return &o->local.motion_filter.max_angle; }, 0, 3.14},
      {"motion_max_time", "motion filter time (s)",
       [](SlamOptions* o) { return &o->local.motion_filter.max_time; }, 0, 1e6},
      {"loop_linear_window", "loop-closure search window (m)",
       [](SlamOptions* o) { return &o->global.search.linear_window; }, 0, 100},
      {"loop_max_window", "loop-closure search window for a pair far apart through the graph (m)",
       [](SlamOptions* o) { return &o->global.max_linear_window; }, 0, 100},
      {"loop_angular_window", "loop-closure search window (rad)",
       [](SlamOptions* o) { return &o->global.search.angular_window; }, 0, 3.1416},
      {"loop_min_score", "score a loop closure needs",
       [](SlamOptions* o) { return &o->global.min_score; }, 0, 1},
      {"loop_max_distance", "node-to-submap distance searched (m)",
       [](SlamOptions* o) { return &o->global.max_constraint_distance; }, 0, 1e4},
      {"loop_sampling", "share of node/submap pairs searched",
       [](SlamOptions* o) { return &o->global.sampling_ratio; }, 0, 1},
      {"novelty_distance",
       "node motion that counts fully towards loop-closure searches (m; 0: every node fully)",
       [](SlamOptions* o) { return &o->global.novelty_distance; }, 0, 1e4},
      {"novelty_angle", "node turn that counts fully towards loop-closure searches (rad)",
       [](SlamOptions* o) { return &o->global.novelty_angle; }, 0, 3.1416},
      {"loop_sigma_t", "loop-closure translation sigma (m)",
       [](SlamOptions* o) { return &o->global.loop_sigma_translation; }, 1e-6, 100},
      {"loop_sigma_r", "loop-closure rotation sigma (rad)",
       [](SlamOptions* o) { return &o->global.loop_sigma_rotation; }, 1e-6, 10},
      {"verify_t", "loop-closure confirmation: translation tolerance (m)",
       [](SlamOptions* o) { return &o->global.verify_translation; }, 0, 100},
      {"verify_r", "loop-closure confirmation: rotation tolerance (rad)",
       [](SlamOptions* o) { return &o->global.verify_rotation; }, 0, 3.1416},
      {"drift_t", "loop-closure drift gate: correction always allowed (m)",
       [](SlamOptions* o) { return &o->global.drift_translation; }, 0, 1e4},
      {"drift_per_m",
       "loop-closure drift gate: correction allowed per metre of graph between node and submap "
       "(0: no gate)",
       [](SlamOptions* o) { return &o->global.drift_per_metre; }, 0, 1e4},
      {"drift_learn",
       "loop-closure drift gate: allowed rate = this times the largest rate verified closures "
       "showed (0: drift_per_m throughout)",
       [](SlamOptions* o) { return &o->global.drift_learn_factor; }, 0, 1e4},
      {"drift_min_per_m", "loop-closure drift gate: the learned rate's floor (m/m)",
       [](SlamOptions* o) { return &o->global.drift_min_per_metre; }, 1e-6, 1e4},
      {"drift_learn_dist",
       "loop-closure drift gate: shortest graph distance a closure's rate is taken over (m)",
       [](SlamOptions* o) { return &o->global.drift_learn_distance; }, 1e-3, 1e6},
      {"drift_sparse_step",
       "loop-closure drift gate: mean travel per node that makes a log sparse (m; 0: never)",
       [](SlamOptions* o) { return &o->global.drift_sparse_step; }, 0, 1e4},
      {"drift_sparse_per_m", "loop-closure drift gate: the rate a sparse log gets (m/m)",
       [](SlamOptions* o) { return &o->global.drift_sparse_per_metre; }, 1e-6, 1e4},
      {"drift_r", "loop-closure drift gate: heading correction always allowed (rad)",
       [](SlamOptions* o) { return &o->global.drift_rotation; }, 0, 3.1416},
      {"drift_r_per_m", "loop-closure drift gate: heading correction allowed per metre (rad)",
       [](SlamOptions* o) { return &o->global.drift_rotation_per_metre; }, 1e-6, 10},
      {"loop_max_sigma",
       "anisotropic loop closures: sigma of a direction the match does not pin (m)",
       [](SlamOptions* o) { return &o->global.loop_max_sigma; }, 1e-3, 1e6},
      {"stack_budget_mb", "loop closure: megabytes of search pyramids kept (the rest rebuilt)",
       [](SlamOptions* o) { return &o->global.stack_budget_mb; }, 0, 1e6},
      {"dense_linear_window", "dense pass search window (m)",
       [](SlamOptions* o) { return &o->global.dense_search.linear_window; }, 0, 10},
      {"dense_angular_window", "dense pass search window (rad)",
       [](SlamOptions* o) { return &o->global.dense_search.angular_window; }, 0, 3.1416},
      {"dense_max_distance", "dense pass: farthest a node may be from a submap's nodes (m)",
       [](SlamOptions* o) { return &o->global.dense_max_distance; }, 0, 1e4},
      {"dense_node_step",
       "dense pass: graph motion (m) after which the next node is searched (0: all)",
       [](SlamOptions* o) { return &o->global.dense_node_step; }, 0, 100},
      {"dense_node_turn", "dense pass: graph turn (rad) after which the next node is searched",
       [](SlamOptions* o) { return &o->global.dense_node_turn; }, 0, 3.1416},
      {"dense_min_score", "score a dense-pass match needs",
       [](SlamOptions* o) { return &o->global.dense_min_score; }, 0, 1},
      {"surface_radius", "point-to-line matching: neighbourhood of a point's line (m)",
       [](SlamOptions* o) { return &o->surface.radius; }, 0.01, 1},
      {"surface_sigma", "point-to-line matching: one point's distance to its line (m)",
       [](SlamOptions* o) { return &o->surface.point_sigma; }, 1e-4, 1},
      {"surface_huber", "point-to-line matching: Huber scale (m)",
       [](SlamOptions* o) { return &o->surface.huber; }, 1e-4, 1},
      {"surface_flatness", "point-to-line matching: largest spread across a line over along it",
       [](SlamOptions* o) { return &o->surface.max_flatness; }, 1e-4, 1},
      {"surface_prior_t", "point-to-line matching: pull towards the grid match (m)",
       [](SlamOptions* o) { return &o->surface.prior_sigma_translation; }, 1e-4, 100},
      {"refine_prior_sigma_t", "map refinement: trust in a scan-to-map match (m)",
       [](SlamOptions* o) { return &o->refinement.prior_sigma_translation; }, 1e-6, 100},
      {"refine_motion_sigma_t", "map refinement: trust in local motion (m)",
       [](SlamOptions* o) { return &o->refinement.motion_sigma_translation; }, 1e-6, 100},
      {"huber", "Huber scale of loop closures (sigmas)",
       [](SlamOptions* o) { return &o->global.optimizer.huber_scale; }, 1e-6, 1e6},
      {"outlier", "whitened error that removes a loop closure",
       [](SlamOptions* o) { return &o->global.outlier_threshold; }, 0, 1e9},
      {"map_occupied_ratio", "ratio map: share of beams ending in a cell that makes it occupied",
       [](SlamOptions* o) { return &o->map.occupied_ratio; }, 1e-6, 1},
      {"map_hit", "final map hit probability (odds model)",
       [](SlamOptions* o) { return &o->map.hit_probability; }, 0.5001, 0.9},
      {"map_miss", "final map miss probability (odds model)",
       [](SlamOptions* o) { return &o->map.miss_probability; }, 0.1, 0.4999},
  };
  return params;
}

struct IntParam {
  const char* name;
  const char* help;
  std::function<int*(SlamOptions*)> field;
  int min, max;
};

const std::vector<IntParam>& IntParams() {
  static const std::vector<IntParam> params = {
      {"dropout_run",
       "beams without an echo between two echoes, at most, taken for dropouts (0: none)",
       [](SlamOptions* o) { return &o->range.dropout_run; }, 0, 100000},
      {"coarse_candidates",
       "local matching: coarse poses searched again finely (0: an exhaustive fine search)",
       [](SlamOptions* o) { return &o->local.coarse_candidates; }, 0, 1000},
      {"scans_per_submap", "scans before a new submap begins (each holds twice this)",
       [](SlamOptions* o) { return &o->local.scans_per_submap; }, 1, 100000},
      {"map_model", "final map: 0 beam-count ratio, 1 hit/miss odds",
       [](SlamOptions* o) { return &o->map.model; }, 0, 1},
      {"loop_min_points", "points the loop-closure filter keeps at least",
       [](SlamOptions* o) { return &o->loop_filter.min_points; }, 1, 100000},
      {"loop_depth", "branch-and-bound pyramid levels",
       [](SlamOptions* o) { return &o->global.search.depth; }, 1, 12},
      {"optimize_every", "nodes between optimisations",
       [](SlamOptions* o) { return &o->global.optimize_every; }, 1, 1000000},
      {"loop_searches_per_node", "loop-closure searches per new node at most (0: no cap)",
       [](SlamOptions* o) { return &o->global.max_searches_per_node; }, 0, 1000000},
      {"loop_searches_per_submap", "loop-closure searches per finished submap at most (0: no cap)",
       [](SlamOptions* o) { return &o->global.max_searches_per_submap; }, 0, 1000000},
      {"dense_per_node", "dense pass: nearest submaps searched per node at most (0: all)",
       [](SlamOptions* o) { return &o->global.dense_max_per_node; }, 0, 1000000},
      {"verify_window", "nodes within which a second loop closure must confirm one (0: off)",
       [](SlamOptions* o) { return &o->global.verify_window; }, 0, 100000},
      {"anisotropic_loops", "loop closures weighted by their match's shape (0: fixed sigmas)",
       [](SlamOptions* o) { return &o->global.anisotropic_loops; }, 0, 1},
      {"dense_known_only", "dense pass: match only echoes on cells the submap saw (0: all)",
       [](SlamOptions* o) { return &o->global.dense_known_only; }, 0, 1},
      {"dense_min_points", "dense pass: echoes on seen cells a match needs",
       [](SlamOptions* o) { return &o->global.dense_min_points; }, 1, 1000000},
      {"loop_reject_edge",
       "loop closures on the border of their search window are refused (0: kept)",
       [](SlamOptions* o) { return &o->global.reject_window_edge; }, 0, 1},
      {"drift_dense", "loop-closure drift gate on the dense pass too (0: the online search only)",
       [](SlamOptions* o) { return &o->global.drift_dense; }, 0, 1},
      {"dense_pass", "rounds of the dense loop-closure pass at the end (0: none)",
       [](SlamOptions* o) { return &o->dense_pass; }, 0, 10},
      {"refine_rounds", "rounds of the final scan-to-map refinement (0: none)",
       [](SlamOptions* o) { return &o->refinement.rounds; }, 0, 100},
      {"refine_surface", "final map refinement against the echoes as points (0: a grid)",
       [](SlamOptions* o) { return &o->refinement.surface; }, 0, 1},
      {"loop_surface",
       "loop closures polished against the submap's echoes as points (0: grid only)",
       [](SlamOptions* o) { return &o->global.surface; }, 0, 1},
      {"local_surface",
       "local matches polished against the submap's echoes as points (0: grid only)",
       [](SlamOptions* o) { return &o->local.surface; }, 0, 1},
      {"final_iterations", "iterations of the final optimisation",
       [](SlamOptions* o) { return &o->final_iterations; }, 0, 100000},
  };
  return params;
}

}  // namespace

void SetSlamParam(SlamOptions* options, const std::string& name, const std::string& value) {
  for (const Param& p : Params()) {
    if (name != p.name) continue;
    double v;
    if (!core::ParseDouble(value, &v) || v < p.min || v > p.max)
      throw core::UsageError("--param " + name + ": expected a number in [" +
                             core::FormatFixed(p.min) + ", " + core::FormatFixed(p.max) +
                             "], got '" + value + "'");
    *p.field(options) = v;
    return;
  }
  for (const IntParam& p : IntParams()) {
    if (name != p.name) continue;
    double v;
    if (!core::ParseDouble(value, &v) || v != static_cast<int>(v) || v < p.min || v > p.max)
      throw core::UsageError("--param " + name + ": expected an integer in [" +
                             std::to_string(p.min) + ", " + std::to_string(p.max) + "], got '" +
                             value + "'");
    *p.field(options) = static_cast<int>(v);
    return;
  }
  throw core::UsageError("--param: unknown parameter '" + name + "' (see --help)");
}

std::string SlamParamHelp() {
  SlamOptions defaults;
  std::string text;
  for (const Param& p : Params())
    text +=
        std::string("\n  ") + p.name + "=" + core::FormatFixed(*p.field(&defaults)) + ": " + p.help;
  for (const IntParam& p : IntParams())
    text +=
        std::string("\n  ") + p.name + "=" + std::to_string(*p.field(&defaults)) + ": " + p.help;
  return text;
}

}  // namespace autonav::slam
