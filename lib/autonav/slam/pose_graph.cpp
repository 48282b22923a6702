// SPDX-License-Identifier: MIT
#include "autonav/slam/pose_graph.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <set>
#include <utility>

#include <Eigen/Dense>

#include "autonav/core/parallel.h"
#include "autonav/core/stopwatch.h"

namespace autonav::slam {
using core::SecondsSince;

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

PoseGraph::PoseGraph(const PoseGraphOptions& options, const ActiveSubmaps& submaps)
    : options_(options),
      submaps_(submaps),
      stacks_(options.search.depth, static_cast<size_t>(options.stack_budget_mb * 1e6)) {}

bool PoseGraph::Sampled(double ratio) {
  // Deterministic sampling: every 1/ratio-th pair, without a random generator.
  sample_accumulator_ += ratio;
  if (sample_accumulator_ < 1) return false;
  sample_accumulator_ -= 1;
  return true;
}

void PoseGraph::AddNode(double t, const core::Pose2& local, std::vector<core::Vec2> points,
                        const std::vector<int>& submaps) {
  const int id = static_cast<int>(nodes_.size());
  travel_.push_back(nodes_.empty() ? 0.0
                                   : travel_.back() + std::hypot(local.x - nodes_.back().local.x,
                                                                 local.y - nodes_.back().local.y));
  nodes_.push_back({t, local, LocalToGlobal(local), std::move(points), submaps, Novelty(local)});
  for (int s : submaps) {
    if (!submap_global_.count(s)) submap_global_[s] = LocalToGlobal(submaps_.all()[s]->local_pose);
    Push({Constraint::Kind::kIntra, s, id, core::Between(submaps_.all()[s]->local_pose, local), 1,
          false, true, std::nullopt});
  }
  std::vector<std::pair<int, int>> pairs;
  for (int s : finished_)
    if (InReach(id, s, WidestReach())) pairs.push_back({id, s});
  SearchSampled(pairs, options_.max_searches_per_node, id);
  if (++nodes_since_optimization_ >= options_.optimize_every)
    Optimize(options_.optimizer.max_iterations, false);
}

void PoseGraph::AddConstraint(const Constraint& constraint) {
  Push(constraint);
  if (constraint.kind == Constraint::Kind::kLoop && constraint.verified) LearnDrift(constraint);
}

void PoseGraph::Push(const Constraint& c) {
  const int index = static_cast<int>(constraints_.size());
  constraints_.push_back(c);
  if (static_cast<int>(constraints_by_node_.size()) <= c.node)
    constraints_by_node_.resize(c.node + 1);
  if (static_cast<int>(constraints_by_submap_.size()) <= c.submap)
    constraints_by_submap_.resize(c.submap + 1);
  constraints_by_node_[c.node].push_back(index);
  constraints_by_submap_[c.submap].push_back(index);
  if (c.kind == Constraint::Kind::kIntra) {
    if (static_cast<int>(submap_span_.size()) <= c.submap)
      submap_span_.resize(c.submap + 1, {std::numeric_limits<int>::max(), -1});
    auto& [first, last] = submap_span_[c.submap];
    first = std::min(first, c.node);
    last = std::max(last, c.node);
  }
}

bool PoseGraph::Tied(int index) const {
  const Constraint& c = constraints_[index];
  if (c.kind == Constraint::Kind::kIntra) return true;
  // Removal happens only inside Optimize, which then refreshes optimized_.
  return index < static_cast<int>(optimized_.size()) && optimized_[index];
}

double PoseGraph::GraphDistance(int node, int submap, double bound) const {
  std::vector<double> dist;
  return Distances(node, static_cast<int>(nodes_.size()) + submap, bound, &dist);
}

std::vector<double> PoseGraph::GraphDistances(int source, double bound) const {
  std::vector<double> dist;
  Distances(source, -1, bound, &dist);
  return dist;
}

double PoseGraph::Distances(int source, int target, double bound,
                            std::vector<double>* distances) const {
  const double inf = std::numeric_limits<double>::infinity();
  const int n_count = static_cast<int>(nodes_.size());
  // Vertices: nodes 0..N-1, then submaps.
  std::vector<double>& dist = *distances;
  dist.assign(n_count + std::max(constraints_by_submap_.size(), submap_global_.size()), inf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[source] = 0;
  queue.push({0, source});
  auto relax = [&](int v, double d) {
    if (d < dist[v] && d <= bound) {
      dist[v] = d;
      queue.push({d, v});
    }
  };
  // A submap sits, along the trajectory, at the middle of its nodes: reaching it from one of them
  // costs their distance along the trajectory, so two overlapping submaps are no shortcut.
  auto centre = [&](int s) {
    if (s >= static_cast<int>(submap_span_.size())) return 0.0;  // no node inserted (injected)
    const auto [first, last] = submap_span_[s];
    return last < 0 ? 0.0 : 0.5 * (travel_[first] + travel_[last]);
  };
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    if (v == target) return d;
    if (v < n_count) {
      if (v > 0) relax(v - 1, d + travel_[v] - travel_[v - 1]);
      if (v + 1 < n_count) relax(v + 1, d + travel_[v + 1] - travel_[v]);
      if (v >= static_cast<int>(constraints_by_node_.size())) continue;
      for (int i : constraints_by_node_[v]) {
        const Constraint& c = constraints_[i];
        if (!Tied(i)) continue;
        const double cost =
            c.kind == Constraint::Kind::kIntra ? std::abs(travel_[v] - centre(c.submap)) : 0.0;
        relax(n_count + c.submap, d + cost);
      }
    } else {
      const double mid = centre(v - n_count);
      for (int i : constraints_by_submap_[v - n_count]) {
        const Constraint& c = constraints_[i];
        if (!Tied(i)) continue;
        const double cost =
            c.kind == Constraint::Kind::kIntra ? std::abs(travel_[c.node] - mid) : 0.0;
        relax(c.node, d + cost);
      }
    }
  }
  return target >= 0 ? dist[target] : inf;
}

double PoseGraph::Novelty(const core::Pose2& local) const {
  if (nodes_.empty() || options_.novelty_distance <= 0 || options_.novelty_angle <= 0) return 1;
  const core::Pose2 d = core::Between(nodes_.back().local, local);
  const double novelty = std::max(std::hypot(d.x, d.y) / options_.novelty_distance,
                                  std::abs(d.theta) / options_.novelty_angle);
  // A floor, so that a node is never out of the search altogether.
  return std::clamp(novelty, 0.05, 1.0);
}

void PoseGraph::SubmapsFinished(const std::vector<int>& ids) {
  for (int s : ids) {
    finished_.push_back(s);
    std::vector<std::pair<int, int>> pairs;
    for (int n = 0; n < static_cast<int>(nodes_.size()); ++n)
      if (InReach(n, s, WidestReach())) pairs.push_back({n, s});
    SearchSampled(pairs, options_.max_searches_per_submap, static_cast<int>(nodes_.size()) + s);
  }
}

bool PoseGraph::InReach(int node, int submap, double reach) const {
  const PoseGraphNode& n = nodes_[node];
  if (std::find(n.submaps.begin(), n.submaps.end(), submap) != n.submaps.end()) return false;
  const core::Pose2& s = submap_global_.at(submap);
  return std::hypot(n.global.x - s.x, n.global.y - s.y) <= reach;
}

double PoseGraph::Reach(const BranchAndBoundOptions& window) const {
  // A wider window than the usual one reaches as much farther.
  return options_.max_constraint_distance +
         std::max(0.0, window.linear_window - options_.search.linear_window);
}

double PoseGraph::WidestReach() const {
  BranchAndBoundOptions widest = options_.search;
  widest.linear_window = std::max(widest.linear_window, options_.max_linear_window);
  return Reach(widest);
}

void PoseGraph::SearchSampled(const std::vector<std::pair<int, int>>& pairs, int cap, int source) {
  if (pairs.empty()) return;
  // Expected searches: min(sampling_ratio, cap / |pairs|) · Σ novelty.
  double ratio = options_.sampling_ratio;
  if (cap > 0) ratio = std::min(ratio, cap / static_cast<double>(pairs.size()));
  std::vector<LoopSearch> searches;
  if (options_.drift_per_metre <= 0) {  // no gate: the whole window for every pair
    for (const auto& [n, s] : pairs)
      if (Sampled(ratio * nodes_[n].novelty))
        searches.emplace_back(n, s, options_.search, options_.min_score, true, kInfinity);
    RunSearches(&searches);
    return;
  }
  const int n_count = static_cast<int>(nodes_.size());
  // Pairs farther apart than this through the graph get the widest window.
  const double far = std::max((std::max(options_.search.linear_window, options_.max_linear_window) -
                               options_.drift_translation) /
                                  DriftRate(),
                              (options_.search.angular_window - options_.drift_rotation) /
                                  options_.drift_rotation_per_metre);
  // Only pairs beyond the usual reach need their graph distance to know whether they are in reach.
  std::vector<double> dist;
  auto distance_of = [&](int n, int s) {
    if (dist.empty()) dist = GraphDistances(source, far);
    return dist[source < n_count ? n_count + s : n];
  };
  std::vector<std::pair<int, int>> reachable;
  for (const auto& [n, s] : pairs)
    if (InReach(n, s, options_.max_constraint_distance) ||
        InReach(n, s, Reach(DriftWindow(distance_of(n, s)))))
      reachable.push_back({n, s});
  if (cap > 0 && !reachable.empty())
    ratio = std::min(options_.sampling_ratio, cap / static_cast<double>(reachable.size()));
  for (const auto& [n, s] : reachable) {
    if (!Sampled(ratio * nodes_[n].novelty)) continue;
    const double distance = distance_of(n, s);
    searches.emplace_back(n, s, DriftWindow(distance), options_.min_score, true, distance);
  }
  RunSearches(&searches);
}

void PoseGraph::RunSearches(std::vector<LoopSearch>* searches) {
  if (searches->empty()) return;
  auto start = std::chrono::steady_clock::now();
  // The matches read the graph as it was before any of them; their results join it in order, so
  // the graph comes out the same for any thread count.
  core::ParallelFor(searches->size(), options_.threads,
                    [&](size_t k) { MatchLoop(&(*searches)[k]); });
  for (const LoopSearch& search : *searches) CommitLoop(search);
  counts_.search_seconds += SecondsSince(start);
}

BranchAndBoundOptions PoseGraph::DriftWindow(double distance) const {
  // A search of the whole window that finds nothing (most searches) is the costly kind; where
  // the graph is tied close by, the gate bounds the window and the search is small.
  BranchAndBoundOptions window = options_.search;
  window.linear_window = std::min(std::max(window.linear_window, options_.max_linear_window),
                                  options_.drift_translation + DriftRate() * distance);
  window.angular_window =
      std::min(window.angular_window,
               options_.drift_rotation + options_.drift_rotation_per_metre * distance);
  return window;
}

double PoseGraph::DriftRate() const {
  if (options_.drift_learn_factor <= 0) return options_.drift_per_metre;
  if (options_.drift_sparse_step > 0 && travel_.size() > 1 &&
      travel_.back() >= options_.drift_sparse_step * static_cast<double>(travel_.size() - 1))
    return options_.drift_sparse_per_metre;
  return std::min(options_.drift_per_metre, std::max(options_.drift_min_per_metre,
                                                     options_.drift_learn_factor * learned_drift_));
}

void PoseGraph::LearnDrift(const Constraint& verified) {
  learned_drift_ = std::max(learned_drift_, verified.drift_rate);
}

std::optional<std::array<double, 9>> PoseGraph::LoopInformation(
    const std::array<double, 9>& match_hessian, double submap_theta) const {
  if (options_.anisotropic_loops == 0) return std::nullopt;
  // The Hessian is over the node's pose in the submap's grid frame; the constraint's translation
  // is in the submap's frame, rotated by submap_theta: H' = Aᵀ H A with A = diag(R, 1).
  Eigen::Matrix3d h;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) h(a, b) = match_hessian[3 * a + b];
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
  rot.topLeftCorner<2, 2>() = Eigen::Rotation2Dd(submap_theta).toRotationMatrix();
  h = rot.transpose() * h * rot;
  const double strongest =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(h.topLeftCorner<2, 2>()).eigenvalues()[1];
  if (!(strongest > 0)) return std::nullopt;
  const double st = options_.loop_sigma_translation, sr = options_.loop_sigma_rotation;
  Eigen::Matrix3d info = h / (strongest * st * st);
  // No direction surer than the configured sigmas, none vaguer than loop_max_sigma.
  if (info(2, 2) > 1 / (sr * sr)) {
    const double f = std::sqrt(1 / (sr * sr) / info(2, 2));
    info.row(2) *= f;
    info.col(2) *= f;
  }
  const double floor = 1 / (options_.loop_max_sigma * options_.loop_max_sigma);
  info.diagonal() += Eigen::Vector3d(floor, floor, floor);
  Eigen::LLT<Eigen::Matrix3d> llt(info);
  if (llt.info() != Eigen::Success) return std::nullopt;
  const Eigen::Matrix3d upper = llt.matrixU();  // info = Uᵀ U, whitened error U e
  std::array<double, 9> sqrt_information;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) sqrt_information[3 * a + b] = upper(a, b);
  return sqrt_information;
}

void PoseGraph::MatchLoop(LoopSearch* search) const {
  const int node = search->node, submap = search->submap;
  const BranchAndBoundOptions& window = search->window;
  // The dense pass's candidates are not filtered by reach before.
  if (!InReach(node, submap, Reach(window))) return;
  const PoseGraphNode& n = nodes_[node];
  const core::Pose2& s_global = submap_global_.at(submap);
  const Submap& s = *submaps_.all()[submap];
  // The node's pose in the submap's grid (local SLAM frame of the submap).
  core::Pose2 initial = core::Compose(s.local_pose, core::Between(s_global, n.global));
  search->result = LoopSearch::Result::kRejected;
  // The dense pass (no verification) starts close enough to know what the submap saw.
  const bool clip = !search->online && options_.dense_known_only != 0;
  std::vector<core::Vec2> seen;
  if (clip) seen = PointsOnKnownCells(s.grid, n.points, initial);
  const std::vector<core::Vec2>& points = clip ? seen : n.points;
  const int needed = clip ? options_.dense_min_points : 1;
  if (static_cast<int>(points.size()) < needed) return;
  const std::shared_ptr<const PrecomputationStack> stack = stacks_.Get(submap, s.grid);
  std::optional<ScanMatch> match =
      MatchBranchAndBound(s.grid, *stack, points, initial, search->min_score, window);
  if (!match) return;
  // An online window narrowed by DriftWindow must not hide a better match farther off: the whole
  // window's best would have been gated, and in a world of look-alike rooms the narrowed search
  // then accepted the near twin instead (an environment-2 map broke, ATE 0.012 -> 1.47 m). A
  // search of the whole window for anything better is cheap: it needs the match's own score.
  // The whole window is the usual one, or twice a wider drift window.
  BranchAndBoundOptions whole = options_.search;
  whole.linear_window =
      std::max(whole.linear_window, std::min(options_.max_linear_window, 2 * window.linear_window));
  if (search->online &&
      (window.linear_window < whole.linear_window ||
       window.angular_window < whole.angular_window) &&
      MatchBranchAndBound(s.grid, *stack, points, initial, match->score + 1e-9, whole)) {
    search->result = LoopSearch::Result::kAliased;
    return;
  }
  if (match->at_window_edge && options_.reject_window_edge != 0) {
    search->result = LoopSearch::Result::kAtEdge;
    return;
  }
  search->fine = RefineScanPose(s.grid, points, match->pose, match->pose, options_.refine);
  if (options_.surface != 0)
    PolishGridMatch(s.surface, points, options_.surface_refine, &search->fine);
  search->score = match->score;
  search->result = LoopSearch::Result::kFound;
}

void PoseGraph::CommitLoop(const LoopSearch& search) {
  using Result = LoopSearch::Result;
  if (search.result == Result::kOutOfReach) return;
  ++counts_.searches;
  if (search.result == Result::kRejected) {
    ++counts_.rejected;
    return;
  }
  if (search.result == Result::kAliased) {
    ++counts_.gated;
    return;
  }
  if (search.result == Result::kAtEdge) {
    ++counts_.at_edge;
    return;
  }
  const int node = search.node, submap = search.submap;
  const Submap& s = *submaps_.all()[submap];
  const core::Pose2& s_global = submap_global_.at(submap);
  // The dense pass's own window (dense_search) already bounds how far its matches may move a
  // node, far below the metres an aliased room is off; the gate there only refused true
  // closures of a map bent by more than drift_t between places already tied (options_).
  const bool gated = search.online || options_.drift_dense != 0;
  const core::Pose2 implied =
      core::Compose(s_global, core::Between(s.local_pose, search.fine.pose));
  if (gated && !WithinDrift(node, submap, implied, search.distance)) {
    ++counts_.gated;
    return;
  }
  // The drift this closure shows: its correction beyond drift_translation per metre of graph.
  double drift_rate = 0;
  if (std::isfinite(search.distance)) {
    const core::Pose2 d = core::Between(nodes_[node].global, implied);
    drift_rate = std::max(0.0, std::hypot(d.x, d.y) - options_.drift_translation) /
                 std::max(search.distance, options_.drift_learn_distance);
  }
  const bool verified = !search.online || options_.verify_window <= 0;
  Push({Constraint::Kind::kLoop, submap, node, core::Between(s.local_pose, search.fine.pose),
        search.score, false, verified,
        LoopInformation(search.fine.match_hessian, s.local_pose.theta), drift_rate});
  ++counts_.accepted;
  if (verified) {
    ++counts_.verified;
    LearnDrift(constraints_.back());
  } else {
    Verify(static_cast<int>(constraints_.size()) - 1);
  }
}

bool PoseGraph::WithinDrift(int node, int submap, const core::Pose2& implied,
                            double distance) const {
  const PoseGraphOptions& o = options_;
  if (o.drift_per_metre <= 0) return true;
  const core::Pose2 d = core::Between(nodes_[node].global, implied);
  const double shift = std::hypot(d.x, d.y), turn = std::abs(d.theta);
  if (shift <= o.drift_translation && turn <= o.drift_rotation) return true;
  // The way through the graph must be long enough to have drifted that far.
  const double needed = std::max((shift - o.drift_translation) / DriftRate(),
                                 (turn - o.drift_rotation) / o.drift_rotation_per_metre);
  if (std::isfinite(distance)) return distance >= needed;
  return GraphDistance(node, submap, needed) >= needed;
}

void PoseGraph::Verify(int index) {
  const Constraint& c = constraints_[index];
  for (int other : constraints_by_submap_[c.submap]) {
    Constraint& o = constraints_[other];
    if (other == index || o.kind != Constraint::Kind::kLoop || o.removed ||
        std::abs(o.node - c.node) > options_.verify_window)
      continue;
    // The motion between the two nodes as local SLAM saw it, and as the two matches imply it.
    const core::Pose2 odometry = core::Between(nodes_[o.node].local, nodes_[c.node].local);
    const core::Pose2 implied = core::Between(o.relative, c.relative);
    const double distance = std::hypot(odometry.x, odometry.y);
    if (std::hypot(implied.x - odometry.x, implied.y - odometry.y) >
            options_.verify_translation + options_.verify_translation_per_metre * distance ||
        std::abs(core::NormalizeAngle(implied.theta - odometry.theta)) > options_.verify_rotation)
      continue;
    for (Constraint* v : {&constraints_[index], &o}) {
      if (!v->verified) ++counts_.verified;
      v->verified = true;
      LearnDrift(*v);
    }
  }
}

void PoseGraph::DenseSearch() {
  std::set<std::pair<int, int>> linked;
  // Pairs with a closure in the graph; an unverified match (likely wrong) is searched again.
  for (const Constraint& c : constraints_)
    if (c.verified && !c.removed) linked.insert({c.node, c.submap});
  // Where each submap's own nodes are: a node far from all of them sees little of the submap
  // (a dense log has thousands of such pairs, and searching them was most of its run time).
  std::map<int, std::vector<core::Vec2>> submap_nodes;
  for (const Constraint& c : constraints_)
    if (c.kind == Constraint::Kind::kIntra)
      submap_nodes[c.submap].push_back(nodes_[c.node].global.position());
  const double near2 = options_.dense_max_distance * options_.dense_max_distance;
  // The squared distance from p to the nearest node of submap s.
  auto distance2 = [&](const core::Vec2& p, int s) {
    double best = std::numeric_limits<double>::infinity();
    for (const core::Vec2& q : submap_nodes[s])
      best = std::min(best, (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y));
    return best;
  };
  const long long before = counts_.accepted;
  std::vector<LoopSearch> searches;
  const core::Pose2* last = nullptr;  // the last node searched
  for (int n = 0; n < static_cast<int>(nodes_.size()); ++n) {
    if (last != nullptr) {
      const core::Pose2 d = core::Between(*last, nodes_[n].global);
      if (std::hypot(d.x, d.y) < options_.dense_node_step &&
          std::abs(d.theta) < options_.dense_node_turn)
        continue;
    }
    last = &nodes_[n].global;
    // The nearest submaps first, at most dense_max_per_node of them.
    std::vector<std::pair<double, int>> near;
    for (int s : finished_) {
      if (linked.count({n, s})) continue;
      const double d2 = distance2(nodes_[n].global.position(), s);
      if (d2 <= near2) near.push_back({d2, s});
    }
    std::sort(near.begin(), near.end());
    if (options_.dense_max_per_node > 0 &&
        static_cast<int>(near.size()) > options_.dense_max_per_node)
      near.resize(options_.dense_max_per_node);
    for (const auto& [d2, s] : near)
      searches.emplace_back(n, s, options_.dense_search, options_.dense_min_score, false,
                            kInfinity);
  }
  // Grouped by submap, so that each submap's search pyramid is built once (StackCache).
  std::stable_sort(searches.begin(), searches.end(),
                   [](const LoopSearch& a, const LoopSearch& b) { return a.submap < b.submap; });
  RunSearches(&searches);
  counts_.dense_accepted += counts_.accepted - before;
}

std::vector<PoseEdge> PoseGraph::Edges(int submap_count) const {
  std::vector<PoseEdge> edges;
  const PoseGraphOptions& o = options_;
  for (const Constraint& c : constraints_) {
    if (c.removed || !c.verified || !submap_global_.count(c.submap)) continue;
    bool loop = c.kind == Constraint::Kind::kLoop;
    edges.push_back({c.submap, submap_count + c.node, c.relative,
                     loop ? o.loop_sigma_translation : o.intra_sigma_translation,
                     loop ? o.loop_sigma_rotation : o.intra_sigma_rotation, loop,
                     c.sqrt_information});
  }
  for (int n = 1; n < static_cast<int>(nodes_.size()); ++n) {
    edges.push_back({submap_count + n - 1, submap_count + n,
                     core::Between(nodes_[n - 1].local, nodes_[n].local),
                     o.odometry_sigma_translation, o.odometry_sigma_rotation, false, std::nullopt});
  }
  return edges;
}

void PoseGraph::RemoveOutliers(const std::vector<core::Pose2>& poses, int submap_count) {
  for (Constraint& c : constraints_) {
    if (c.kind != Constraint::Kind::kLoop || c.removed || !c.verified) continue;
    PoseEdge e{c.submap,
               submap_count + c.node,
               c.relative,
               options_.loop_sigma_translation,
               options_.loop_sigma_rotation,
               true,
               c.sqrt_information};
    double r[3];
    EdgeError(e, poses, r);
    if (std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) > options_.outlier_threshold) {
      c.removed = true;
      ++counts_.removed;
    }
  }
}

void PoseGraph::Optimize(int max_iterations, bool remove_outliers) {
  nodes_since_optimization_ = 0;
  if (nodes_.empty()) return;
  auto start = std::chrono::steady_clock::now();
  // Variables: submaps 0..S-1 (ids are dense and grow in order), then nodes.
  const int submap_count = static_cast<int>(submap_global_.size());
  std::vector<core::Pose2> poses;
  for (int s = 0; s < submap_count; ++s) poses.push_back(submap_global_.at(s));
  for (const PoseGraphNode& n : nodes_) poses.push_back(n.global);
  OptimizerOptions opt = options_.optimizer;
  opt.max_iterations = max_iterations;
  // The first node stays where local SLAM put it: the map frame is its odometry frame.
  OptimizePoseGraph(&poses, Edges(submap_count), submap_count, opt);
  const long long before = counts_.removed;
  if (remove_outliers) RemoveOutliers(poses, submap_count);
  if (counts_.removed != before) OptimizePoseGraph(&poses, Edges(submap_count), submap_count, opt);
  optimized_.resize(constraints_.size());
  for (size_t i = 0; i < constraints_.size(); ++i)
    optimized_[i] = constraints_[i].verified && !constraints_[i].removed;
  for (int s = 0; s < submap_count; ++s) submap_global_[s] = poses[s];
  for (size_t n = 0; n < nodes_.size(); ++n) nodes_[n].global = poses[submap_count + n];
  // Later nodes and submaps follow the newest node's correction.
  local_to_global_ = core::Compose(nodes_.back().global, core::Inverse(nodes_.back().local));
  ++counts_.optimizations;
  counts_.optimize_seconds += SecondsSince(start);
}

}  // namespace autonav::slam
