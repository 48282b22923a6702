// SPDX-License-Identifier: MIT
#include "autonav/smt/problem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "autonav/core/error.h"
#include "autonav/core/format.h"
#include "autonav/core/saturate.h"

namespace autonav::smt {
namespace {

constexpr int kGridDecimals = 9;
constexpr double kGridStep = 1e-9;
// Beyond this magnitude the grid is finer than a double's resolution; values stay unsnapped.
constexpr double kSnapLimit = 1e6;
constexpr double kNoise = 1e-12;
// Reachable boxes are computed in floating point; they are widened by this much so that rounding
// never makes them smaller than the exact ones.
constexpr double kReachSlack = 1e-6;
// More way-points than any planning query needs; keeps the formula size in check.
constexpr int kMaxSteps = 100000;
// Geodesic pruning's limits: beyond them, the reachable boxes alone.
constexpr long long kMaxGeodesicPairs = 20000000;
// The geodesic grid's cells: coarser cells beyond that.
constexpr double kMaxGeodesicCells = 4e7;

double Snap(double v) {
  double d = v;
  core::ParseDouble(core::FormatFixed(v, kGridDecimals), &d);
  return d;
}

// Sums of decimal inputs such as 4 - 0.201 land a few ulps off the grid value they stand for;
// that value is taken as is rather than rounded a whole grid step outward.
bool IsNoise(double grid_value, double v) {
  return std::fabs(grid_value - v) <= kNoise * std::max(1.0, std::fabs(v));
}

std::string Point(core::Vec2 p) {
  return "(" + core::FormatFixed(p.x) + ", " + core::FormatFixed(p.y) + ")";
}

std::string RectText(const core::Rect& r) {
  return core::FormatFixed(r.xmin) + "," + core::FormatFixed(r.ymin) + "," +
         core::FormatFixed(r.xmax) + "," + core::FormatFixed(r.ymax);
}

void CheckValues(const EncodeOptions& o) {
  auto finite = [](core::Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); };
  if (!finite(o.start) || !finite(o.goal)) throw core::UsageError("start and goal must be finite");
  if (o.steps < 1) throw core::UsageError("--steps must be at least 1");
  if (o.steps > kMaxSteps) {
    throw core::UsageError("--steps must be at most " + std::to_string(kMaxSteps));
  }
  // A move under a tenth of a millimetre means nothing to a robot, and the geodesic pruning's grid
  // of such moves (cells of max_step / 8) made a 2 m map take minutes.
  if (!(o.max_step >= 1e-4 && o.max_step <= 1e6))
    throw core::UsageError("--max-step must be in [0.0001, 1000000] m, got " +
                           core::FormatFixed(o.max_step, 12));
  if (!(o.inflate >= 0)) throw core::UsageError("--inflate must not be negative");
  if (!(o.margin >= 0)) throw core::UsageError("--margin must not be negative");
  if (o.objective != "none" && o.objective != "length") {
    throw core::UsageError("--objective must be none or length, got '" + o.objective + "'");
  }
  if (o.metric != "euclid" && o.metric != "l1" && o.metric != "linf") {
    throw core::UsageError("--metric must be euclid, l1 or linf, got '" + o.metric + "'");
  }
  if (o.polygon < 4 || o.polygon > 1024) {
    throw core::UsageError("--polygon must be between 4 and 1024, got " +
                           std::to_string(o.polygon));
  }
  if (o.bounds && !(o.bounds->xmin < o.bounds->xmax && o.bounds->ymin < o.bounds->ymax)) {
    throw core::UsageError("--bounds " + RectText(*o.bounds) +
                           " is empty: need x0 < x1 and y0 < y1");
  }
}

// --bounds, else the file's `# bounds=`, else the box around the obstacles and the discs at the
// start and goal (so that neither falls outside once the box is shrunk by the clearance).
core::Rect ResolveBounds(const EncodeOptions& o, const core::Obstacles& obstacles,
                         std::string* origin) {
  if (o.bounds) {
    *origin = "--bounds";
    return *o.bounds;
  }
  if (obstacles.bounds) {
    *origin = "file";
    return *obstacles.bounds;
  }
  *origin = "box";
  double c = o.inflate + o.margin;
  core::Rect box = core::Rect{o.start.x, o.start.y, o.start.x, o.start.y}.Inflated(c);
  box = box.Union(core::Rect{o.goal.x, o.goal.y, o.goal.x, o.goal.y}.Inflated(c));
  for (const core::Rect& r : obstacles.rects) box = box.Union(r);
  return box;
}

void CheckPoint(const Problem& p, const char* label, core::Vec2 q) {
  const core::Rect& b = p.waypoint_bounds;
  std::string clearance = core::FormatFixed(p.clearance());
  if (!b.Contains(q)) {
    std::string where = p.bounds_origin == "file" ? " (from " + p.source + ")" : "";
    throw core::UsageError(std::string(label) + " " + Point(q) + " lies outside the bounds " +
                           RectText(p.map_bounds) + where + " shrunk by " + clearance + " m");
  }
  for (size_t k = 0; k < p.inflated.size(); ++k) {
    if (p.inflated[k].ContainsStrictly(q)) {
      throw core::InputError(p.source, 0,
                             std::string(label) + " " + Point(q) + " lies inside obstacle " +
                                 std::to_string(k) + " inflated by " + clearance + " m");
    }
  }
}

// Whether the closed boxes are strictly apart along one axis: then every segment inside `a` lies
// strictly beyond one face of `b` (which satisfies both encodings' obstacle constraints).
bool Separated(const core::Rect& a, const core::Rect& b) {
  return a.xmax < b.xmin || b.xmax < a.xmin || a.ymax < b.ymin || b.ymax < a.ymin;
}

// The geodesic pruning's grid (smt/encodings.md, "Geodesic pruning"): square cells of side `h`
// over the way-point bounds; a cell is blocked when it lies strictly inside one inflated obstacle
// (no point of it is free), and `dist` holds each cell's 8-connected BFS distance through
// unblocked cells from the cells holding a point.
class ReachGrid {
 public:
  // Over `w`: the way-point bounds, or a part of them that holds every path that matters.
  ReachGrid(const Problem& p, double h, const core::Rect& w) : h_(h), origin_{w.xmin, w.ymin} {
    nx_ = std::max(1, core::CeilToInt(w.Width() / h));
    ny_ = std::max(1, core::CeilToInt(w.Height() / h));
    blocked_.assign(Size(), 0);
    for (const core::Rect& r : p.inflated) {
      auto [i0, i1] = Range(r.xmin, r.xmax, origin_.x, nx_);
      auto [j0, j1] = Range(r.ymin, r.ymax, origin_.y, ny_);
      for (int j = j0; j <= j1; ++j) {
        double y0 = origin_.y + j * h_;
        if (!(y0 > r.ymin + kReachSlack && y0 + h_ < r.ymax - kReachSlack)) continue;
        for (int i = i0; i <= i1; ++i) {
          double x0 = origin_.x + i * h_;
          if (x0 > r.xmin + kReachSlack && x0 + h_ < r.xmax - kReachSlack)
            blocked_[Index(i, j)] = 1;
        }
      }
    }
  }

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  size_t Size() const { return static_cast<size_t>(nx_) * ny_; }
  size_t Index(int i, int j) const { return static_cast<size_t>(j) * nx_ + i; }

  // The cells whose closed squares meet [lo, hi] (widened by kReachSlack), clamped to the grid;
  // empty (first > second) when the interval lies beyond it.
  std::pair<int, int> Range(double lo, double hi, double origin, int n) const {
    int a = core::FloorToInt((lo - kReachSlack - origin) / h_) - 1;
    int b = core::FloorToInt((hi + kReachSlack - origin) / h_);
    return {std::max(a, 0), std::min(b, n - 1)};
  }
  std::pair<int, int> XRange(double lo, double hi) const { return Range(lo, hi, origin_.x, nx_); }
  std::pair<int, int> YRange(double lo, double hi) const { return Range(lo, hi, origin_.y, ny_); }

  std::vector<int> Distances(core::Vec2 from) const {
    std::vector<int> dist(Size(), kFar);
    std::vector<size_t> queue;
    auto [i0, i1] = XRange(from.x, from.x);
    auto [j0, j1] = YRange(from.y, from.y);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        size_t c = Index(i, j);
        if (blocked_[c] || dist[c] == 0) continue;
        dist[c] = 0;
        queue.push_back(c);
      }
    }
    for (size_t head = 0; head < queue.size(); ++head) {
      size_t c = queue[head];
      int i = static_cast<int>(c % nx_), j = static_cast<int>(c / nx_);
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
          size_t n = Index(a, b);
          if (blocked_[n] || dist[n] != kFar) continue;
          dist[n] = dist[c] + 1;
          queue.push_back(n);
        }
      }
    }
    return dist;
  }

  static constexpr int kFar = std::numeric_limits<int>::max();

 private:
  double h_;
  core::Vec2 origin_;
  int nx_ = 1, ny_ = 1;
  std::vector<char> blocked_;
};

// The geodesic grid's cell side: small enough for an inflated obstacle (at least 2 clearances
// wide) to hold 2 whole cells, at most V / 8, and coarser when the grid would exceed
// kMaxGeodesicCells.
double GeodesicCell(const Problem& p, const core::Rect& w) {
  const EncodeOptions& o = p.options;
  double h = std::min(o.max_step / 8, std::max(p.clearance() / 2, o.max_step / 64));
  return std::max(h, std::sqrt(w.Width() * w.Height() / kMaxGeodesicCells));
}

// The most BFS moves the cell of a way-point `steps` moves from the start (or goal) can be away
// from it (smt/encodings.md): a path of L-inf length l through free space joins its end cells by
// at most floor(l / h) + 1 moves between unblocked cells, and `steps` moves have l < steps * V.
// One more move absorbs the rounding of steps * V / h.
int StepLimit(long long steps, double max_step, double h) {
  double cells = std::floor(static_cast<double>(steps) * max_step / h + 1e-9) + 2;
  return static_cast<int>(std::min(cells, static_cast<double>(ReachGrid::kFar - 1)));
}

// For each inflated obstacle, the least BFS distance of a cell that meets the obstacle widened by
// V: a way-point whose segment can touch the obstacle lies in such a cell.
std::vector<int> NearestDistances(const Problem& p, const ReachGrid& grid,
                                  const std::vector<int>& dist) {
  double v = p.options.max_step + kReachSlack;
  std::vector<int> nearest(p.inflated.size(), ReachGrid::kFar);
  for (size_t k = 0; k < p.inflated.size(); ++k) {
    const core::Rect& b = p.inflated[k];
    auto [i0, i1] = grid.XRange(b.xmin - v, b.xmax + v);
    auto [j0, j1] = grid.YRange(b.ymin - v, b.ymax + v);
    int least = ReachGrid::kFar;
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) least = std::min(least, dist[grid.Index(i, j)]);
    }
    nearest[k] = least;
  }
  return nearest;
}

// Geodesic pruning (smt/encodings.md): for t < split, obstacle k keeps its pair when a cell near
// it (NearestDistances) lies within StepLimit(t) of the start; for t >= split the same with
// way-point t + 1 and StepLimit(M - t - 1) from the goal. `split` is chosen to keep the fewest
// pairs. Returns false (no change) when there would be too many pairs to test.
bool GeodesicPairs(Problem* p, const std::vector<std::optional<core::Rect>>& reach) {
  const EncodeOptions& o = p->options;
  const int m = o.steps;
  const int n = p->obstacle_count;
  if (1LL * m * n > kMaxGeodesicPairs) return false;
  // Every segment lies in the bounding box of the reachable boxes, so the grid need cover only
  // that (a curve inside it joins its cells inside it): on a large map with a short query, a
  // small part of the bounds.
  core::Rect area = p->waypoint_bounds;
  if (std::all_of(reach.begin(), reach.end(), [](const auto& r) { return r.has_value(); })) {
    area = *reach.front();
    for (const auto& r : reach) area = area.Union(*r);
  }
  double h = GeodesicCell(*p, area);
  ReachGrid grid(*p, h, area);
  std::vector<int> from_start = NearestDistances(*p, grid, grid.Distances(o.start));
  std::vector<int> from_goal = NearestDistances(*p, grid, grid.Distances(o.goal));
  std::vector<std::vector<char>> forward(m), backward(m);
  std::vector<long long> fcount(m, 0), bcount(m, 0);
  for (int t = 0; t < m; ++t) {
    forward[t].assign(n, 0);
    backward[t].assign(n, 0);
    if (!reach[t] || !reach[t + 1]) continue;
    core::Rect hull = reach[t]->Union(*reach[t + 1]);
    int lf = StepLimit(t, o.max_step, h);
    int lb = StepLimit(m - t - 1, o.max_step, h);
    for (int k = 0; k < n; ++k) {
      const core::Rect& b = p->inflated[k];
      if (b.xmin > hull.xmax || hull.xmin > b.xmax || b.ymin > hull.ymax || hull.ymin > b.ymax) {
        continue;
      }
      if (from_start[k] <= lf) forward[t][k] = 1, ++fcount[t];
      if (from_goal[k] <= lb) backward[t][k] = 1, ++bcount[t];
    }
  }
  if (o.geodesic_band) {
    for (const auto& [t, k] : o.forced) {
      if (t >= 0 && t < m && k >= 0 && k < n) forward[t][k] = backward[t][k] = 2;
    }
    for (int t = 0; t < m; ++t) {
      for (int k = 0; k < n; ++k) {
        if (forward[t][k] == 2 || (forward[t][k] && backward[t][k])) p->pairs.push_back({t, k});
      }
    }
    p->geodesic_split = -1;
    p->geodesic_cell = h;
    return true;
  }
  // split = the number of forward steps; keep sum(fcount[< split]) + sum(bcount[>= split]) least.
  long long total = 0;
  for (int t = 0; t < m; ++t) total += bcount[t];
  long long best = total;
  int split = 0;
  for (int t = 0; t < m; ++t) {
    total += fcount[t] - bcount[t];
    if (total < best) best = total, split = t + 1;
  }
  for (int t = 0; t < m; ++t) {
    const std::vector<char>& keep = t < split ? forward[t] : backward[t];
    for (int k = 0; k < n; ++k) {
      if (keep[k]) p->pairs.push_back({t, k});
    }
  }
  p->geodesic_split = split;
  p->geodesic_cell = h;
  return true;
}

// All pairs, or with `prune` only those whose segment's reachable box can meet the obstacle and,
// tighter, that the geodesic test keeps. A pair whose way-points cannot both be reached
// constrains nothing in any model: the formula is unsatisfiable through Init, Goal and Mov
// alone, so dropping it is exact too.
void ComputePairs(Problem* p, bool prune) {
  p->pruned = prune;
  std::vector<std::optional<core::Rect>> reach;
  if (prune) {
    for (int t = 0; t <= p->options.steps; ++t) reach.push_back(ReachableBox(*p, t));
  }
  for (int t = 0; t < p->options.steps; ++t) {
    std::optional<core::Rect> segment;
    if (prune) {
      if (!reach[t] || !reach[t + 1]) continue;
      segment = reach[t]->Union(*reach[t + 1]);
    }
    for (int k = 0; k < p->obstacle_count; ++k) {
      if (segment && Separated(*segment, p->inflated[k])) continue;
      p->pairs.push_back({t, k});
    }
  }
  p->box_pairs = static_cast<long long>(p->pairs.size());
  if (!prune || !p->options.geodesic) return;
  std::vector<SegmentObstacle> box = std::move(p->pairs);
  p->pairs.clear();
  if (!GeodesicPairs(p, reach)) p->pairs = std::move(box);
}

}  // namespace

double SnapDown(double v) {
  if (!(std::fabs(v) < kSnapLimit)) return v;
  double d = Snap(v);
  if (d > v && !IsNoise(d, v)) d = Snap(d - kGridStep);
  return d;
}

double SnapUp(double v) {
  if (!(std::fabs(v) < kSnapLimit)) return v;
  double d = Snap(v);
  if (d < v && !IsNoise(d, v)) d = Snap(d + kGridStep);
  return d;
}

Problem MakeProblem(const EncodeOptions& options, const core::Obstacles& obstacles,
                    const std::string& source, bool prune) {
  CheckValues(options);
  Problem p;
  p.options = options;
  p.source = source;
  p.obstacle_count = static_cast<int>(obstacles.rects.size());
  p.map_bounds = ResolveBounds(options, obstacles, &p.bounds_origin);
  double c = p.clearance();
  const core::Rect& m = p.map_bounds;
  p.waypoint_bounds = {SnapUp(m.xmin + c), SnapUp(m.ymin + c), SnapDown(m.xmax - c),
                       SnapDown(m.ymax - c)};
  const core::Rect& w = p.waypoint_bounds;
  if (!(w.xmin <= w.xmax && w.ymin <= w.ymax)) {
    throw core::UsageError("the bounds " + RectText(m) + " leave no room for a disc of radius " +
                           core::FormatFixed(c) + " m");
  }
  for (const core::Rect& r : obstacles.rects) {
    p.inflated.push_back(
        {SnapDown(r.xmin - c), SnapDown(r.ymin - c), SnapUp(r.xmax + c), SnapUp(r.ymax + c)});
  }
  CheckPoint(p, "start", options.start);
  CheckPoint(p, "goal", options.goal);
  double linf = std::max(std::fabs(options.goal.x - options.start.x),
                         std::fabs(options.goal.y - options.start.y));
  p.trivially_infeasible = linf >= options.steps * options.max_step;
  ComputePairs(&p, prune);
  return p;
}

std::optional<int> GeodesicStepBound(const Problem& p) {
  const EncodeOptions& o = p.options;
  double h = GeodesicCell(p, p.waypoint_bounds);
  ReachGrid grid(p, h, p.waypoint_bounds);
  std::vector<int> dist = grid.Distances(o.start);
  auto [i0, i1] = grid.XRange(o.goal.x, o.goal.x);
  auto [j0, j1] = grid.YRange(o.goal.y, o.goal.y);
  int g = ReachGrid::kFar;
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) g = std::min(g, dist[grid.Index(i, j)]);
  }
  if (g == ReachGrid::kFar) return std::nullopt;
  // The least M with StepLimit(M) >= g, searched upwards from the bound's closed form.
  long long m = std::max(1LL, static_cast<long long>(std::floor((g - 2) * h / o.max_step)));
  while (m > 1 && StepLimit(m - 1, o.max_step, h) >= g) --m;
  while (StepLimit(m, o.max_step, h) < g) ++m;
  return static_cast<int>(std::min<long long>(m, kMaxSteps));
}

std::optional<core::Rect> ReachableBox(const Problem& p, int t) {
  const EncodeOptions& o = p.options;
  double from_start = t * o.max_step;
  double to_goal = (o.steps - t) * o.max_step;
  const core::Rect& w = p.waypoint_bounds;
  core::Rect r{std::max({o.start.x - from_start, o.goal.x - to_goal, w.xmin}),
               std::max({o.start.y - from_start, o.goal.y - to_goal, w.ymin}),
               std::min({o.start.x + from_start, o.goal.x + to_goal, w.xmax}),
               std::min({o.start.y + from_start, o.goal.y + to_goal, w.ymax})};
  r = r.Inflated(kReachSlack);
  if (r.xmin > r.xmax || r.ymin > r.ymax) return std::nullopt;
  return r;
}

}  // namespace autonav::smt
