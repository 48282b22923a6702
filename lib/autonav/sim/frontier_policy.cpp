// SPDX-License-Identifier: MIT
// Frontier exploration (Yamauchi 1997) on the belief map: a frontier is a free block next to an
// unknown one, in a cluster of at least min_frontier blocks; the robot plans on the belief grid
// inflated by its radius plus a margin (unknown blocks count as obstacles, so it only drives
// where it has seen free space), goes to the nearest node from which a frontier lies within
// view, turns to it unless the laser sees it already, and re-plans as the map grows. A frontier
// that stays after the robot went and looked (a crevice no beam can reach) is set aside.
// Exploration ends when no frontier is reachable.
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

#include "autonav/core/saturate.h"
#include "autonav/plan/grid_graph.h"
#include "autonav/sim/explore_policy.h"

namespace autonav::sim {
namespace {

using plan::NodeId;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr NodeId kNone = std::numeric_limits<NodeId>::max();

class FrontierPolicy : public ExplorePolicy {
 public:
  FrontierPolicy() {
    params_.Declare("margin", &margin_, 0, "metres of planning clearance beyond the radius");
    params_.Declare("replan", &replan_, 0.05, "seconds between re-plans");
    params_.Declare("switch", &switch_, 0, "metres a new frontier must be nearer to switch");
    params_.Declare("lookahead", &lookahead_, 0.05, "pure pursuit lookahead, metres");
    params_.Declare("spin", &spin_, 0, "1: look all round before starting; 0: do not");
    params_.Declare("min_frontier", &min_frontier_, 1, "blocks a frontier needs to count");
  }
  std::string name() const override { return "frontier"; }

  void Setup(const SimOptions& sim, uint64_t /*seed*/) override {
    sim_ = sim;
    PursuitOptions po;
    po.lookahead = lookahead_;
    // Near enough to look: no braking, no stops at corners; the margin absorbs the cutting.
    po.tolerance = 0.2;
    po.decel = 1e3;
    po.corner = std::numbers::pi;
    pursuit_ = std::make_unique<PurePursuit>(po, sim.robot.max_speed, sim.robot.max_turn);
    mode_ = spin_ > 0 ? Mode::kSpin : Mode::kPlan;
  }

  Decision Decide(const PolicyInput& in) override;

  void AddStats(core::Stats* stats) const override {
    stats->Set("replans", replans_);
    stats->Set("frontier_targets", targets_);
    stats->Set("frontiers_set_aside", set_aside_);
    stats->Set("spin_s", mode_time_[0]);
    stats->Set("go_s", mode_time_[2]);
    stats->Set("face_s", mode_time_[3]);
  }

 private:
  enum class Mode { kSpin, kPlan, kGo, kFace, kDone };

  bool Replan(const PolicyInput& in);
  Decision Go(const PolicyInput& in);
  Decision Face(const PolicyInput& in);
  bool IsFrontier(const grid::Map& belief, int block) const;
  std::vector<int> Frontiers(const grid::Map& belief) const;
  void MarkGoals(const grid::Map& belief);
  NodeId StartNode(core::Vec2 p) const;
  void Dijkstra(NodeId start);
  void SetAside(core::Vec2 around, const grid::Map& belief);

  double margin_ = 0.1;
  double replan_ = 1.0;
  double switch_ = 1.0;
  double lookahead_ = 0.4;
  double spin_ = 1;
  double min_frontier_ = 5;
  SimOptions sim_;
  std::unique_ptr<PurePursuit> pursuit_;
  Mode mode_ = Mode::kPlan;
  double spun_ = 0, last_heading_ = 0;
  bool spin_started_ = false;
  double last_plan_ = -kInf;
  double best_progress_ = 0, progress_time_ = 0;
  long long blocked_ = 0;
  // The planning grid of the last re-plan and what it found.
  std::unique_ptr<grid::Map> belief_;
  std::unique_ptr<plan::GridGraph> graph_;
  std::vector<int> goal_frontier_;  // per node: a frontier block in view, or -1
  std::vector<double> dist_;
  std::vector<NodeId> parent_;
  std::vector<uint8_t> set_aside_mask_;  // per belief block
  core::Vec2 target_;
  core::Vec2 target_frontier_;
  int target_block_ = 0;  // the belief block of target_frontier_
  bool has_target_ = false;
  bool faced_ = false;
  long long replans_ = 0, targets_ = 0, set_aside_ = 0;
  double mode_time_[5] = {0, 0, 0, 0, 0};  // seconds spent in each mode
};

Decision FrontierPolicy::Decide(const PolicyInput& in) {
  mode_time_[static_cast<int>(mode_)] += sim_.dt;
  switch (mode_) {
    case Mode::kSpin: {
      if (spin_started_) spun_ += std::abs(core::NormalizeAngle(in.pose.theta - last_heading_));
      spin_started_ = true;
      last_heading_ = in.pose.theta;
      if (spun_ < 2 * std::numbers::pi) return {{0, sim_.robot.max_turn}};
      mode_ = Mode::kPlan;
      return {};
    }
    case Mode::kPlan:
      if (!Replan(in)) {
        mode_ = Mode::kDone;
        return {{}, true};
      }
      mode_ = Mode::kGo;
      return {};
    case Mode::kGo:
      return Go(in);
    case Mode::kFace:
      return Face(in);
    case Mode::kDone:
      return {{}, true};
  }
  return {};
}

Decision FrontierPolicy::Go(const PolicyInput& in) {
  blocked_ += in.blocked;
  if (blocked_ > 200 || in.t - progress_time_ > 15) {  // stuck, or not getting closer
    SetAside(target_, in.map->belief());
    mode_ = Mode::kPlan;
    return {};
  }
  if (in.t - last_plan_ >= replan_ && !Replan(in)) {
    mode_ = Mode::kDone;
    return {{}, true};
  }
  Velocity v = pursuit_->Control(in.pose);
  const double left = pursuit_->length() - pursuit_->progress();
  if (left < best_progress_ - 0.05) {
    best_progress_ = left;
    progress_time_ = in.t;
  }
  if (!pursuit_->arrived()) return {v};
  mode_ = Mode::kFace;
  faced_ = false;
  return {};
}

// At the target: look at the frontier (unless the laser sees it already), take a scan, and set
// aside whatever frontier is still in view from here. A frontier seen meanwhile needs none of it.
Decision FrontierPolicy::Face(const PolicyInput& in) {
  if (!IsFrontier(in.map->belief(), target_block_)) {
    mode_ = Mode::kPlan;
    return {};
  }
  const core::Vec2 d = target_frontier_ - in.pose.position();
  const double bearing =
      core::NormalizeAngle(std::atan2(d.y, d.x) - in.pose.theta - sim_.lidar.offset.theta);
  const double half_fov = sim_.lidar.fov * std::numbers::pi / 360;
  if (!faced_ && std::abs(bearing) > std::max(0.05, half_fov - 0.2)) {
    const double w = std::clamp(2 * bearing, -sim_.robot.max_turn, sim_.robot.max_turn);
    return {{0, std::copysign(std::max(std::abs(w), 0.2), w)}};
  }
  if (!faced_) {
    faced_ = true;  // the next scan is taken from here
    return {};
  }
  if (!in.scan) return {};
  SetAside(target_, in.map->belief());
  mode_ = Mode::kPlan;
  return {};
}

bool FrontierPolicy::IsFrontier(const grid::Map& belief, int block) const {
  const int w = belief.width(), i = block % w, j = block / w;
  auto unknown = [&](int a, int b) {
    return belief.InBounds(a, b) && belief.at(a, b) == grid::Cell::kUnknown;
  };
  return belief.at(i, j) == grid::Cell::kFree && !set_aside_mask_[block] &&
         (unknown(i + 1, j) || unknown(i - 1, j) || unknown(i, j + 1) || unknown(i, j - 1));
}

// The frontier blocks (free, 4-adjacent to an unknown block, not set aside) grouped into
// 8-connected clusters; clusters smaller than min_frontier blocks are dropped. They are mostly
// the corners of furniture and walls, where a beam crossed the free part of a block and no beam
// hit its solid part, so the unknown block beside it lies inside the obstacle.
std::vector<int> FrontierPolicy::Frontiers(const grid::Map& belief) const {
  const int w = belief.width(), h = belief.height();
  std::vector<uint8_t> mark(static_cast<size_t>(w) * h, 0);  // 1 frontier, 2 clustered
  for (int k = 0; k < w * h; ++k) mark[k] = IsFrontier(belief, k);
  std::vector<int> kept, cluster;
  for (int k = 0; k < w * h; ++k) {
    if (mark[k] != 1) continue;
    cluster.assign(1, k);
    mark[k] = 2;
    for (size_t n = 0; n < cluster.size(); ++n) {
      const int ci = cluster[n] % w, cj = cluster[n] / w;
      for (int j = std::max(0, cj - 1); j <= std::min(h - 1, cj + 1); ++j) {
        for (int i = std::max(0, ci - 1); i <= std::min(w - 1, ci + 1); ++i) {
          if (mark[j * w + i] != 1) continue;
          mark[j * w + i] = 2;
          cluster.push_back(j * w + i);
        }
      }
    }
    if (static_cast<double>(cluster.size()) >= min_frontier_) {
      kept.insert(kept.end(), cluster.begin(), cluster.end());
    }
  }
  return kept;
}

// Stamps, for every free node, a frontier block within view distance of its point.
void FrontierPolicy::MarkGoals(const grid::Map& belief) {
  const plan::GridGraph& g = *graph_;
  goal_frontier_.assign(g.padded_size(), -1);
  const double view = sim_.robot.radius + margin_ + 3 * belief.resolution();
  const int reach = core::CeilToInt(view / belief.resolution());
  const int w = belief.width();
  for (int f : Frontiers(belief)) {
    const int i = f % w, j = f / w;
    for (int y = std::max(0, j - reach); y <= std::min(g.height() - 1, j + reach); ++y) {
      for (int x = std::max(0, i - reach); x <= std::min(g.width() - 1, i + reach); ++x) {
        NodeId id = g.Id(x, y);
        if (goal_frontier_[id] >= 0 || !g.Free(id)) continue;
        if (std::hypot(x - i, y - j) * belief.resolution() <= view) goal_frontier_[id] = f;
      }
    }
  }
}

// The robot's node, or the nearest free node within half a metre when that one is blocked.
NodeId FrontierPolicy::StartNode(core::Vec2 p) const {
  const plan::GridGraph& g = *graph_;
  int x, y;
  if (!g.NodeAt(p, &x, &y)) return kNone;
  if (g.Free(x, y)) return g.Id(x, y);
  const int reach = core::CeilToInt(0.5 / g.step());
  NodeId best = kNone;
  double best_d = kInf;
  for (int v = y - reach; v <= y + reach; ++v) {
    for (int u = x - reach; u <= x + reach; ++u) {
      double d = core::Distance(p, g.NodePoint(u, v));
      if (g.Free(u, v) && d < best_d) {
        best_d = d;
        best = g.Id(u, v);
      }
    }
  }
  return best;
}

// Shortest paths on the 8-connected grid without corner cutting, as the planners search it.
void FrontierPolicy::Dijkstra(NodeId start) {
  const plan::GridGraph& g = *graph_;
  dist_.assign(g.padded_size(), kInf);
  parent_.assign(g.padded_size(), kNone);
  using Item = std::pair<double, NodeId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist_[start] = 0;
  open.push({0, start});
  const int s = g.stride();
  const int dx[8] = {1, -1, 0, 0, 1, -1, 1, -1}, dy[8] = {0, 0, 1, -1, 1, 1, -1, -1};
  while (!open.empty()) {
    auto [d, id] = open.top();
    open.pop();
    if (d > dist_[id]) continue;
    for (int k = 0; k < 8; ++k) {
      NodeId n = static_cast<NodeId>(static_cast<long long>(id) + dx[k] + dy[k] * s);
      if (!g.Free(n)) continue;
      if (k >= 4 && (!g.Free(static_cast<NodeId>(id + dx[k])) ||
                     !g.Free(static_cast<NodeId>(static_cast<long long>(id) + dy[k] * s)))) {
        continue;
      }
      double nd = d + (k < 4 ? 1.0 : std::numbers::sqrt2);
      if (nd < dist_[n]) {
        dist_[n] = nd;
        parent_[n] = id;
        open.push({nd, n});
      }
    }
  }
}

bool FrontierPolicy::Replan(const PolicyInput& in) {
  ++replans_;
  last_plan_ = in.t;
  belief_ = std::make_unique<grid::Map>(in.map->belief());
  if (set_aside_mask_.empty()) set_aside_mask_.assign(belief_->CellCount(), 0);
  plan::GridOptions options;
  options.inflate = sim_.robot.radius + margin_;
  graph_ = std::make_unique<plan::GridGraph>(*belief_, options);
  MarkGoals(*belief_);
  const plan::GridGraph& g = *graph_;
  NodeId start = StartNode(in.pose.position());
  if (start == kNone) return false;
  Dijkstra(start);
  // The nearest goal node; the current target stays unless another is clearly nearer.
  NodeId best = kNone, current = kNone;
  int tx = -1, ty = -1;
  if (has_target_ && g.NodeAt(target_, &tx, &ty) && goal_frontier_[g.Id(tx, ty)] >= 0 &&
      dist_[g.Id(tx, ty)] < kInf) {
    current = g.Id(tx, ty);
  }
  for (NodeId id = 0; id < g.padded_size(); ++id) {
    if (goal_frontier_[id] >= 0 && dist_[id] < kInf && (best == kNone || dist_[id] < dist_[best])) {
      best = id;
    }
  }
  if (best == kNone) return false;
  if (current != kNone && dist_[current] * g.step() <= dist_[best] * g.step() + switch_) {
    best = current;
  }
  // The path: the robot, then the nodes where the direction changes.
  std::vector<NodeId> nodes;
  for (NodeId id = best; id != kNone; id = parent_[id]) nodes.push_back(id);
  std::vector<core::Vec2> path{in.pose.position()};
  for (size_t k = nodes.size(); k-- > 0;) {
    bool turn = k == 0 || k + 1 == nodes.size() ||
                nodes[k + 1] + nodes[k - 1] != 2 * static_cast<long long>(nodes[k]);
    if (turn) path.push_back(g.NodePoint(g.X(nodes[k]), g.Y(nodes[k])));
  }
  const core::Vec2 target = g.NodePoint(g.X(best), g.Y(best));
  if (!has_target_ || !(target == target_)) {
    ++targets_;
    best_progress_ = kInf;
    progress_time_ = in.t;
    blocked_ = 0;
  }
  has_target_ = true;
  target_ = target;
  const int f = goal_frontier_[best];
  target_block_ = f;
  target_frontier_ = belief_->CellCenter(f % belief_->width(), f / belief_->width());
  pursuit_->SetPath(std::move(path));
  return true;
}

// Sets aside the frontier blocks in view of `around`: the robot looked from there.
void FrontierPolicy::SetAside(core::Vec2 around, const grid::Map& b) {
  has_target_ = false;
  if (set_aside_mask_.empty()) return;
  // One block more than the goal stamping's view, so rounding cannot leave the frontier in view.
  const double view = sim_.robot.radius + margin_ + 4 * b.resolution();
  for (int j = 0; j < b.height(); ++j) {
    for (int i = 0; i < b.width(); ++i) {
      // Only free blocks can be frontiers; unknown ones may become frontiers of their own later.
      if (b.at(i, j) != grid::Cell::kFree || set_aside_mask_[j * b.width() + i]) continue;
      if (core::Distance(b.CellCenter(i, j), around) <= view) {
        set_aside_mask_[j * b.width() + i] = 1;
        ++set_aside_;
      }
    }
  }
}

}  // namespace

std::unique_ptr<ExplorePolicy> MakeFrontierPolicy() { return std::make_unique<FrontierPolicy>(); }

}  // namespace autonav::sim
