// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "autonav/core/pose2.h"
#include "autonav/slam/branch_and_bound_matcher.h"
#include "autonav/slam/pose_graph_optimizer.h"
#include "autonav/slam/scan_refiner.h"
#include "autonav/slam/stack_cache.h"
#include "autonav/slam/submaps.h"
#include "autonav/slam/surface_model.h"

namespace autonav::slam {

struct PoseGraphOptions {
  // How much the local SLAM result is trusted: scan-in-submap poses and node-to-node motion.
  double intra_sigma_translation = 0.05, intra_sigma_rotation = 0.02;
  double odometry_sigma_translation = 0.05, odometry_sigma_rotation = 0.02;
  // Loop closures: accurate when right, hence small sigmas, and behind a Huber loss.
  double loop_sigma_translation = 0.02, loop_sigma_rotation = 0.01;
  OptimizerOptions optimizer{1, 50, 1e-6};
  BranchAndBoundOptions search;  // the loop-closure search window and pyramid depth
  // A pair that far apart through the graph that drift can have moved it more than
  // search.linear_window is searched in a window as wide as that drift, up to this, and from as
  // much farther away: a big loop (Killian Court's, hundreds of metres of corridor) comes back
  // metres off, and a window of the usual 5 m never finds where it closes.
  double max_linear_window = 12;        // m
  double max_constraint_distance = 15;  // metres between a node and a submap's origin
  double min_score = 0.55;              // to accept a loop-closure match
  double sampling_ratio = 0.3;          // share of (node, submap) pairs tried
  // ... but at most this many searches (expected) per new node and per newly finished submap
  // (0: no cap): a dense log in a small building has hundreds of submaps within reach of every
  // node, and the search, not the mapping, then took nine tenths of the run.
  int max_searches_per_node = 10;
  int max_searches_per_submap = 100;
  // A node's share of those searches is its novelty: its motion since the previous node over
  // novelty_distance (or its turn over novelty_angle), at most 1. A log recorded at 5 Hz has
  // nodes 7 cm apart that see almost the same scan; searching each as fully as a node a metre on
  // spent the run on repeated searches. 0 turns it off (every node counts fully). It relies on
  // the drift gate below: a sparser search otherwise lets look-alike rooms close wrongly.
  double novelty_distance = 0.5;      // m
  double novelty_angle = 0.35;        // rad (20°)
  RefineOptions refine{1, 1, 1, 30};  // sub-cell refinement of a loop-closure match
  int surface = 1;  // then polished against the submap's echoes as points (SurfaceModel)
  SurfaceRefineOptions surface_refine;
  int optimize_every = 30;  // nodes between optimisations
  // The dense pass at the end: once the graph is consistent, every node is matched against every
  // nearby finished submap in a small window, which needs a lower score to be safe and averages
  // out the error of single matches.
  BranchAndBoundOptions dense_search{1.0, 0.1745, 0.004, 5};
  double dense_min_score = 0.5;
  double dense_max_distance = 5;  // m: from the node to the nearest node of the submap
  int dense_max_per_node = 6;     // the nearest submaps searched per node (0: all)
  // The dense pass searches a node only once the graph's poses have moved dense_node_step (or
  // turned dense_node_turn) since the last node it searched: a 5 Hz log has nodes 7 cm apart that
  // see nearly the same scan, and searching each was a third of its run, for no accuracy. The
  // Radish logs' nodes are 0.55-0.75 m apart: nearly all are searched still. 0: every node.
  double dense_node_step = 0.25, dense_node_turn = 0.15;  // m, rad
  // The dense pass matches only the node's echoes that fall on cells the submap has seen, at the
  // node's current estimate (PointsOnKnownCells); at least dense_min_points of them. With every
  // echo, a node at the edge of a submap is pulled towards it by a few millimetres, and thousands
  // of such closures shrink a map by 0.4-1 %. The online search is not clipped: its
  // estimate can be metres off, so which echoes the submap saw is not known there.
  int dense_known_only = 1;
  int dense_min_points = 20;
  double outlier_threshold = 8;  // whitened error that marks a loop closure wrong
  // Bytes of branch-and-bound pyramids kept (StackCache); the rest are rebuilt when needed.
  double stack_budget_mb = 100;
  int threads = 1;  // for the loop-closure searches (0: every hardware thread)
  // A match on the border of its search window is refused (ScanMatch::at_window_edge): the true
  // pose may lie beyond it, and aliased places put their wrong matches there. Judged against an
  // exact truth, nearly every wrong dense-pass closure of a maze exploration was one (1.0 m off
  // in a ±1 m window).
  int reject_window_edge = 1;
  // A loop closure joins the graph only once another closure of a nearby node (at most
  // verify_window nodes apart) to the same submap agrees with it: the two must imply the motion
  // between their nodes that local SLAM measured, within verify_translation (plus
  // verify_translation_per_metre of that motion) and verify_rotation. A single match can be a
  // corridor or a room that looks like another; two independent matches that agree rarely are.
  // 0 turns the check off (every accepted match joins at once).
  int verify_window = 10;
  // Loop closures weighted by the shape of their match (the grid term's Hessian) instead of by
  // fixed sigmas: the best-pinned direction gets loop_sigma_translation, a direction the match
  // hardly pins (along a corridor) proportionally less weight, at worst loop_max_sigma. A
  // corridor match that slid along the corridor then cannot drag the map along it.
  int anisotropic_loops = 1;  // 0: fixed sigmas
  double loop_max_sigma = 2;  // m
  double verify_translation = 0.1, verify_translation_per_metre = 0.05;
  double verify_rotation = 0.05;
  // A loop closure must not ask the current estimate to move more than the drift that can have
  // built up since the node and the submap were last tied together: drift_translation plus
  // drift_per_metre of the shortest way between them through the graph (along the trajectory,
  // free across loop closures already optimised), and likewise for the heading. Aliasing worlds (a
  // row of identical rooms, a corridor with doors at a fixed pitch) give matches that score as well
  // as true ones, agree with their neighbours, and lie metres off a graph that is only centimetres
  // wrong. The online search's window is cut to the same bound (DriftWindow): a match beyond it
  // would be refused, and where the graph is tied close by the search is then small and cheap.
  // drift_per_metre = 0 turns both off.
  double drift_translation = 0.3, drift_per_metre = 0.05;  // m, m/m
  // The translation rate the gate uses is learned from the closures verified so far: each asked
  // for a correction of shift - drift_translation over its graph distance (at least
  // drift_learn_distance, so that a short way does not make a few centimetres of match noise a
  // large rate); the gate allows drift_learn_factor times the largest such rate, but at least
  // drift_min_per_metre and at most drift_per_metre. True closures of a log with noisy odometry
  // ask a few per cent per metre at most, while look-alike rooms 4 m apart ask more than that of
  // a graph that drifted centimetres: one fixed rate cannot tell those apart in both, a rate
  // learned from the log's own closures can. drift_learn_factor = 0 turns learning off
  // (drift_per_metre throughout). The floor is what a log's first long loop gets, before any
  // closure has shown a rate: too low, and the closure that brings the robot back to its start
  // is refused.
  double drift_learn_factor = 2, drift_min_per_metre = 0.035, drift_learn_distance = 10;
  // A sparse log (at least drift_sparse_step metres of travel per node on average so far, as the
  // Radish logs' 0.55-0.75 m) gets drift_sparse_per_metre instead of the learned rate: its local
  // SLAM drifts faster, and its first long loop comes before any closure can show that. Dense
  // (5 Hz) logs, 0.07-0.09 m per node, keep the learned gate. drift_sparse_step = 0 turns this
  // off.
  double drift_sparse_step = 0.3, drift_sparse_per_metre = 0.06;
  double drift_rotation = 0.1, drift_rotation_per_metre = 0.01;  // rad, rad/m
  // The gate on the dense pass too (1), or on the online search only (0). The dense pass's small
  // window already bounds its corrections, and a gate there refuses the true closures a bent map
  // needs most.
  int drift_dense = 0;
};

struct PoseGraphNode {
  double t = 0;
  core::Pose2 local;
  core::Pose2 global;
  std::vector<core::Vec2> points;  // filtered echoes for loop closure, robot frame
  std::vector<int> submaps;        // submaps it was inserted into
  double novelty = 1;              // in (0, 1]: see PoseGraphOptions::novelty_distance
};

struct Constraint {
  enum class Kind { kIntra, kLoop };
  Kind kind = Kind::kIntra;
  int submap = 0;
  int node = 0;
  core::Pose2 relative;  // the node's pose in the submap's frame
  double score = 0;
  bool removed = false;  // a loop closure found inconsistent by the optimisation
  // A loop closure confirmed by another (PoseGraphOptions::verify_window); only verified ones
  // are optimised. Intra-submap constraints are verified from the start.
  bool verified = true;
  // The loop closure's own information shape (PoseGraphOptions::anisotropic_loops).
  std::optional<std::array<double, 9>> sqrt_information;
  // The drift per metre of graph the closure asked the estimate to correct when it was found
  // (PoseGraphOptions::drift_learn_factor); 0 for a closure of the dense pass.
  double drift_rate = 0;
};

struct PoseGraphCounts {
  long long searches = 0;        // loop-closure matches tried
  long long dense_accepted = 0;  // of `accepted`, found by the dense pass
  long long accepted = 0;        // scored at least min_score
  long long rejected = 0;        // scored below
  long long gated = 0;           // scored enough but asked for more correction than drift explains
  long long at_edge = 0;         // scored enough but on the border of the search window
  long long verified = 0;        // accepted and confirmed by a second, agreeing closure
  long long removed = 0;         // accepted, then dropped as outliers after optimisation
  long long optimizations = 0;
  double search_seconds = 0;
  double optimize_seconds = 0;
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
  // Adds a constraint directly (tests inject false loop closures this way); a verified loop
  // closure counts into the learned drift rate as a found one does.
  void AddConstraint(const Constraint& constraint);
  // Optimises (with outlier removal) now.
  // Loop closures that stay far off after optimisation are removed only when `remove_outliers`
  // (at the end): early in a loop, true closures are far off too, before the graph has bent.
  void Optimize(int max_iterations, bool remove_outliers);

  const std::vector<PoseGraphNode>& nodes() const { return nodes_; }
  const std::vector<Constraint>& constraints() const { return constraints_; }
  const PoseGraphCounts& counts() const { return counts_; }
  const StackCache& stacks() const { return stacks_; }
  // Frees the search pyramids: after the last search, before the final map is drawn.
  void ReleaseSearchData() { stacks_.Clear(); }
  // The optimised global pose of a submap (grown on first sight from the local→global estimate).
  core::Pose2 SubmapGlobal(int id) const { return submap_global_.at(id); }
  // Where a local-SLAM pose is in the global frame, by the newest submap's correction.
  core::Pose2 LocalToGlobal(const core::Pose2& local) const {
    return core::Compose(local_to_global_, local);
  }

  // The length of the shortest way from the node to the submap through the graph: along the
  // trajectory (the distance local SLAM travelled), and free across loop closures already
  // optimised (Tied). Infinity when it is longer than `bound`.
  double GraphDistance(int node, int submap, double bound) const;
  // The same from one vertex (a node, or submap s as nodes().size() + s) to every vertex, in that
  // numbering: one search for all the pairs a new node or a finished submap is searched in.
  std::vector<double> GraphDistances(int source, double bound) const;
  // Whether a match that puts the node at `implied` (global) asks for no more correction of the
  // current estimate than drift along the graph could explain (PoseGraphOptions::drift_per_metre).
  // `distance` is the pair's graph distance when the caller has it (the online search computed
  // it for its window); infinity makes WithinDrift search the graph itself.
  bool WithinDrift(int node, int submap, const core::Pose2& implied,
                   double distance = std::numeric_limits<double>::infinity()) const;
  // The online search's window for a pair `distance` apart through the graph: no wider than the
  // correction WithinDrift lets a match ask for (a match beyond it would be refused anyway).
  BranchAndBoundOptions DriftWindow(double distance) const;
  // The translation drift per metre the gate allows now (PoseGraphOptions::drift_learn_factor).
  double DriftRate() const;

 private:
  // One loop-closure search of a (node, submap) pair: what to search, then what it found.
  struct LoopSearch {
    LoopSearch(int node_in, int submap_in, const BranchAndBoundOptions& window_in,
               double min_score_in, bool online_in, double distance_in)
        : node(node_in),
          submap(submap_in),
          window(window_in),
          min_score(min_score_in),
          online(online_in),
          distance(distance_in) {}
    int node = 0, submap = 0;
    BranchAndBoundOptions window;
    double min_score = 0;
    bool online = true;  // needs verification and the whole-window check; the dense pass does not
    double distance = std::numeric_limits<double>::infinity();  // through the graph, when known
    enum class Result { kOutOfReach, kRejected, kAliased, kAtEdge, kFound };
    Result result = Result::kOutOfReach;
    double score = 0;
    Refinement fine;  // the match in the submap's grid frame
  };
  // Matches every search (on options_.threads threads), then commits them in order.
  void RunSearches(std::vector<LoopSearch>* searches);
  // The matching part: reads the graph only, so searches can run side by side.
  void MatchLoop(LoopSearch* search) const;
  // Judges a match against the graph (drift gate) and adds it as a closure (to verify).
  void CommitLoop(const LoopSearch& search);
  // Counts a verified closure's drift rate into the learned one.
  void LearnDrift(const Constraint& verified);
  // The whitening of a loop closure from its match's Hessian (see anisotropic_loops).
  std::optional<std::array<double, 9>> LoopInformation(const std::array<double, 9>& match_hessian,
                                                       double submap_theta) const;
  // An intra-submap constraint, or a loop closure that was in the graph at the last
  // optimisation (a newer one has not moved the estimate yet).
  bool Tied(int index) const;
  // Marks the new loop closure `index` and the earlier ones it agrees with as verified.
  void Verify(int index);
  bool Sampled(double ratio);
  // Not one of the node's own submaps, and within `reach` of the submap's origin.
  bool InReach(int node, int submap, double reach) const;
  // max_constraint_distance, plus what a search window wider than the usual one adds.
  double Reach(const BranchAndBoundOptions& window) const;
  // The reach of the widest online window (max_linear_window).
  double WidestReach() const;
  // Searches `pairs` (node, submap) at sampling_ratio, or fewer so that about `cap` are searched,
  // each pair further weighted by its node's novelty.
  // `source` is the vertex all the pairs share (see GraphDistances): the node or the submap.
  void SearchSampled(const std::vector<std::pair<int, int>>& pairs, int cap, int source);
  // Dijkstra from `source` up to `bound` (see GraphDistance), stopping early at `target` (-1:
  // none); fills `dist` and returns the distance to `target`.
  double Distances(int source, int target, double bound, std::vector<double>* dist) const;
  double Novelty(const core::Pose2& local) const;
  // Appends a constraint and indexes it by node and submap.
  void Push(const Constraint& constraint);
  std::vector<PoseEdge> Edges(int submap_count) const;
  void RemoveOutliers(const std::vector<core::Pose2>& poses, int submap_count);

  PoseGraphOptions options_;
  const ActiveSubmaps& submaps_;
  std::vector<PoseGraphNode> nodes_;
  std::vector<Constraint> constraints_;
  std::map<int, core::Pose2> submap_global_;
  std::vector<int> finished_;  // finished submaps, in the order they finished
  mutable StackCache stacks_;
  // Indices into constraints_ of each node's and each submap's constraints.
  std::vector<std::vector<int>> constraints_by_node_, constraints_by_submap_;
  std::vector<std::pair<int, int>> submap_span_;  // first and last node inserted in each submap
  std::vector<double> travel_;   // each node's distance along the trajectory (local SLAM)
  std::vector<char> optimized_;  // per constraint: verified and kept at the last optimisation
  core::Pose2 local_to_global_;
  double sample_accumulator_ = 0;
  double learned_drift_ = 0;  // the largest drift_rate of a verified closure
  int nodes_since_optimization_ = 0;
  PoseGraphCounts counts_;
};

}  // namespace autonav::slam
