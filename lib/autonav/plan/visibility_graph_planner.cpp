// SPDX-License-Identifier: MIT
// The exact Euclidean shortest path for a disc among axis-aligned rectangles: the obstacles
// inflated by the robot radius R block their open interiors; the path bends only at corners of
// the rectangles inflated by R + margin (the margin keeps tangent segments off the blocked
// boundary despite rounding). A* runs over start, goal and the corners, finding the visible
// neighbours of a node when it is expanded, with two exact prunings: a corner inside another
// rectangle or outside the bounds is never on a path, and a shortest path is tangent to the
// rectangle at every corner it bends at.
#include <algorithm>
#include <cmath>

#include "autonav/core/error.h"
#include "autonav/core/format.h"
#include "autonav/core/saturate.h"
#include "autonav/plan/planner.h"
#include "autonav/plan/search_space.h"
#include "autonav/plan/segment_cells.h"

namespace autonav::plan {
namespace {

using core::Rect;
using core::Vec2;

// Whether segment a-b meets the open interior of r (Liang-Barsky on the open box).
bool EntersInterior(Vec2 a, Vec2 b, const Rect& r) {
  double t0 = 0, t1 = 1;
  const double p[2] = {a.x, a.y}, d[2] = {b.x - a.x, b.y - a.y};
  const double lo[2] = {r.xmin, r.ymin}, hi[2] = {r.xmax, r.ymax};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0) {
      if (!(p[k] > lo[k] && p[k] < hi[k])) return false;
      continue;
    }
    double u = (lo[k] - p[k]) / d[k], v = (hi[k] - p[k]) / d[k];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
    if (t0 >= t1) return false;
  }
  return true;
}

struct Corner {
  Vec2 p;
  int sx = 0, sy = 0;  // outward direction of the corner; 0 for start and goal
};

class VisibilityGraphPlanner : public Planner {
 public:
  VisibilityGraphPlanner() {
    params_.Declare("margin", &margin_, 0, "metres the corner nodes sit beyond the inflation");
  }
  std::string name() const override { return "visgraph"; }
  bool uses_obstacles() const override { return true; }
  void Setup(const Environment& env) override;
  PlanResult Solve(const Query& query) override;
  long long graph_nodes() const override { return static_cast<long long>(nodes_.size()); }
  long long graph_edges() const override { return -1; }

 private:
  bool Visible(Vec2 a, Vec2 b);
  int Inside(Vec2 p) const;  // index of a blocking rectangle whose interior holds p, or -1
  void BuildBuckets();
  // False (with the message) when p is outside the bounds or inside an inflated obstacle.
  bool Valid(Vec2 p, const std::string& what, std::string* message) const;

  double margin_ = 1e-3;
  double inflate_ = 0;
  Rect bounds_;
  std::vector<Rect> blocking_;
  std::vector<Corner> nodes_;  // [0] start, [1] goal, then the usable corners
  // Uniform buckets of rectangle indices over `area_`, for the visibility tests.
  Rect area_;
  double bucket_ = 1;
  int bx_ = 1, by_ = 1;
  std::vector<std::vector<int>> buckets_;
  std::vector<unsigned> stamp_;
  unsigned test_ = 0;
  SearchSpace space_;
  OpenList open_{&space_};
};

void VisibilityGraphPlanner::Setup(const Environment& env) {
  if (env.obstacles == nullptr) throw core::UsageError("visgraph needs --obstacles FILE");
  inflate_ = env.inflate;
  bounds_ = env.bounds;
  blocking_.clear();
  for (const Rect& r : env.obstacles->rects) blocking_.push_back(r.Inflated(inflate_));
  BuildBuckets();
  nodes_.assign(2, Corner{});
  for (const Rect& r : env.obstacles->rects) {
    Rect c = r.Inflated(inflate_ + margin_);
    for (int sx : {-1, 1}) {
      for (int sy : {-1, 1}) {
        Vec2 p{sx < 0 ? c.xmin : c.xmax, sy < 0 ? c.ymin : c.ymax};
        if (bounds_.Contains(p) && Inside(p) < 0) nodes_.push_back({p, sx, sy});
      }
    }
  }
}

void VisibilityGraphPlanner::BuildBuckets() {
  area_ = bounds_;
  for (const Rect& r : blocking_) area_ = area_.Union(r);
  const double side = std::max({area_.Width(), area_.Height(), 1e-9});
  const int n = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(blocking_.size()))));
  bucket_ = side / n;
  bx_ = std::max(1, core::CeilToInt(area_.Width() / bucket_));
  by_ = std::max(1, core::CeilToInt(area_.Height() / bucket_));
  buckets_.assign(static_cast<size_t>(bx_) * by_, {});
  for (size_t k = 0; k < blocking_.size(); ++k) {
    const Rect& r = blocking_[k];
    int i0 = std::clamp(static_cast<int>((r.xmin - area_.xmin) / bucket_), 0, bx_ - 1);
    int i1 = std::clamp(static_cast<int>((r.xmax - area_.xmin) / bucket_), 0, bx_ - 1);
    int j0 = std::clamp(static_cast<int>((r.ymin - area_.ymin) / bucket_), 0, by_ - 1);
    int j1 = std::clamp(static_cast<int>((r.ymax - area_.ymin) / bucket_), 0, by_ - 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) buckets_[static_cast<size_t>(j) * bx_ + i].push_back(int(k));
  }
  stamp_.assign(blocking_.size(), 0);
}

int VisibilityGraphPlanner::Inside(Vec2 p) const {
  // A rectangle whose interior holds p is listed in p's bucket (points outside the bucket area
  // are outside every rectangle). The lowest index wins, for stable messages.
  const int i = core::FloorToInt((p.x - area_.xmin) / bucket_);
  const int j = core::FloorToInt((p.y - area_.ymin) / bucket_);
  int found = -1;
  for (int jj = std::max(0, j - 1); jj <= std::min(by_ - 1, j + 1); ++jj) {
    for (int ii = std::max(0, i - 1); ii <= std::min(bx_ - 1, i + 1); ++ii) {
      for (int k : buckets_[static_cast<size_t>(jj) * bx_ + ii]) {
        if (blocking_[k].ContainsStrictly(p) && (found < 0 || k < found)) found = k;
      }
    }
  }
  return found;
}

bool VisibilityGraphPlanner::Visible(Vec2 a, Vec2 b) {
  if (++test_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    test_ = 1;
  }
  auto u = [&](double x) { return (x - area_.xmin) / bucket_; };
  auto v = [&](double y) { return (y - area_.ymin) / bucket_; };
  return ForEachCellOnSegment(u(a.x), v(a.y), u(b.x), v(b.y), 1e-9, [&](int i, int j) {
    if (i < 0 || j < 0 || i >= bx_ || j >= by_) return true;
    for (int k : buckets_[static_cast<size_t>(j) * bx_ + i]) {
      if (stamp_[k] == test_) continue;
      stamp_[k] = test_;
      if (EntersInterior(a, b, blocking_[k])) return false;
    }
    return true;
  });
}

bool VisibilityGraphPlanner::Valid(Vec2 p, const std::string& what, std::string* message) const {
  auto point = [](Vec2 q) {
    return "(" + core::FormatFixed(q.x) + ", " + core::FormatFixed(q.y) + ")";
  };
  if (!bounds_.Contains(p)) {
    *message = what + " " + point(p) + " lies outside the bounds [" +
               core::FormatFixed(bounds_.xmin) + ", " + core::FormatFixed(bounds_.xmax) + "] x [" +
               core::FormatFixed(bounds_.ymin) + ", " + core::FormatFixed(bounds_.ymax) + "]";
    return false;
  }
  int k = Inside(p);
  if (k >= 0) {
    *message = what + " " + point(p) + " lies inside obstacle " + std::to_string(k) +
               " inflated by the robot radius " + core::FormatFixed(inflate_) + " m";
    return false;
  }
  return true;
}

PlanResult VisibilityGraphPlanner::Solve(const Query& query) {
  PlanResult result;
  if (!Valid(query.start, "start", &result.message)) {
    result.status = Status::kInvalidStart;
    return result;
  }
  if (!Valid(query.goal, "goal", &result.message)) {
    result.status = Status::kInvalidGoal;
    return result;
  }
  nodes_[0].p = query.start;
  nodes_[1].p = query.goal;
  const Vec2 goal = query.goal;
  const NodeId n = static_cast<NodeId>(nodes_.size());
  space_.NewSearch(n);
  open_.Clear();
  space_.Reach(0, 0, SearchSpace::kNone);
  open_.Push(core::Distance(query.start, goal), 0, 0);
  // A path bends at a corner only along lines that support its rectangle there.
  auto tangent = [](const Corner& c, Vec2 d) { return c.sx * c.sy * d.x * d.y <= 0; };
  NodeId u;
  while (open_.Pop(&u)) {
    ++result.expansions;
    if (u == 1) break;
    const Vec2 pu = nodes_[u].p;
    const double gu = space_[u].g;
    for (NodeId v = 1; v < n; ++v) {
      if (space_.Seen(v) && space_.Closed(v)) continue;
      const Vec2 d = nodes_[v].p - pu;
      if (!tangent(nodes_[u], d) || !tangent(nodes_[v], d)) continue;
      const double ng = gu + std::sqrt(d.x * d.x + d.y * d.y);
      if (space_.Seen(v) && ng >= space_[v].g) continue;
      ++result.generated;
      if (!Visible(pu, nodes_[v].p)) continue;
      if (!space_.Seen(v)) {
        space_.Reach(v, ng, u);
        open_.Push(ng + core::Distance(nodes_[v].p, goal), ng, v);
      } else {
        space_[v].g = ng;
        space_[v].parent = u;
        open_.Push(ng + core::Distance(nodes_[v].p, goal), ng, v);
      }
    }
  }
  if (!space_.Seen(1) || !space_.Closed(1)) {
    result.status = Status::kNoPath;
    return result;
  }
  for (NodeId id : space_.PathTo(1)) result.plan.points.push_back(nodes_[id].p);
  if (result.plan.points.size() == 2 && result.plan.points[0] == result.plan.points[1]) {
    result.plan.points.pop_back();
  }
  result.length = space_[1].g;
  result.status = Status::kSolved;
  return result;
}

}  // namespace

std::unique_ptr<Planner> MakeVisibilityGraphPlanner() {
  return std::make_unique<VisibilityGraphPlanner>();
}

}  // namespace autonav::plan
