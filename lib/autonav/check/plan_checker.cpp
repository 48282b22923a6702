// SPDX-License-Identifier: MIT
#include "autonav/check/plan_checker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "autonav/core/format.h"

namespace autonav::check {
namespace {

using core::Vec2;

std::string Point(Vec2 p) {
  return "(" + core::FormatFixed(p.x) + ", " + core::FormatFixed(p.y) + ")";
}

bool Blocked(const grid::Map& map, int i, int j, bool unknown_blocks) {
  grid::Cell c = map.at(i, j);
  return c == grid::Cell::kOccupied || (unknown_blocks && c == grid::Cell::kUnknown);
}

// The blocked cell nearest to segment [a, b] among those within `window` of it. Rows are scanned
// only over the columns that the window's bounding box can touch in that row.
struct Nearest {
  double distance = std::numeric_limits<double>::infinity();
  int i = -1, j = -1;
};

Nearest NearestBlocked(const grid::Map& map, Vec2 a, Vec2 b, double window, bool unknown_blocks) {
  Nearest best;
  const double res = map.resolution();
  int j0, j1, unused;
  map.WorldToCell({0, std::min(a.y, b.y) - window}, &unused, &j0);
  map.WorldToCell({0, std::max(a.y, b.y) + window}, &unused, &j1);
  j0 = std::max(j0, 0);
  j1 = std::min(j1, map.height() - 1);
  for (int j = j0; j <= j1; ++j) {
    // x-range of the segment where its y lies within this row's strip widened by the window.
    double ylo = map.origin().y + j * res - window, yhi = ylo + res + 2 * window;
    double xlo = std::min(a.x, b.x), xhi = std::max(a.x, b.x);
    if (a.y != b.y) {
      double t0 = (ylo - a.y) / (b.y - a.y), t1 = (yhi - a.y) / (b.y - a.y);
      if (t0 > t1) std::swap(t0, t1);
      t0 = std::clamp(t0, 0.0, 1.0);
      t1 = std::clamp(t1, 0.0, 1.0);
      double xa = a.x + t0 * (b.x - a.x), xb = a.x + t1 * (b.x - a.x);
      xlo = std::min(xa, xb);
      xhi = std::max(xa, xb);
    }
    int i0, i1;
    map.WorldToCell({xlo - window, 0}, &i0, &unused);
    map.WorldToCell({xhi + window, 0}, &i1, &unused);
    i0 = std::max(i0, 0);
    i1 = std::min(i1, map.width() - 1);
    for (int i = i0; i <= i1; ++i) {
      if (!Blocked(map, i, j, unknown_blocks)) continue;
      double d = core::SegmentRectDistance(a, b, map.CellRect(i, j));
      if (d < best.distance) best = {d, i, j};
    }
  }
  return best;
}

}  // namespace

CheckResult CheckPlan(const grid::Map& map, const core::Plan& plan, const CheckOptions& options) {
  CheckResult result;
  const auto& pts = plan.points;
  const double window = options.inflate + 1.0;
  result.clearance = std::numeric_limits<double>::infinity();
  auto fail = [&](Verdict v, int segment, Vec2 where, std::string message) {
    result.verdict = v;
    result.segment = segment;
    result.where = where;
    result.message = std::move(message);
    return result;
  };
  if (options.start && core::Distance(pts.front(), *options.start) > options.tolerance) {
    return fail(
        Verdict::kWrongStart, 0, pts.front(),
        "plan starts at " + Point(pts.front()) + ", not at the start " + Point(*options.start));
  }
  if (options.goal && core::Distance(pts.back(), *options.goal) > options.tolerance) {
    return fail(Verdict::kWrongGoal, static_cast<int>(pts.size()) - 1, pts.back(),
                "plan ends at " + Point(pts.back()) + ", not at the goal " + Point(*options.goal));
  }
  core::Rect bounds = map.Bounds();
  for (size_t k = 0; k < pts.size(); ++k) {
    if (!bounds.Contains(pts[k])) {
      return fail(Verdict::kOutsideMap, static_cast<int>(k), pts[k],
                  "way-point " + std::to_string(k) + " " + Point(pts[k]) + " lies outside the map");
    }
  }
  size_t segments = pts.size() > 1 ? pts.size() - 1 : 1;
  for (size_t k = 0; k < segments; ++k) {
    Vec2 a = pts[k], b = pts[std::min(k + 1, pts.size() - 1)];
    result.length += core::Distance(a, b);
    Nearest n = NearestBlocked(map, a, b, window, options.unknown_blocks);
    result.clearance = std::min(result.clearance, n.distance);
    if (n.distance < options.inflate || n.distance == 0) {  // overlap blocks even a point
      Vec2 c = map.CellCenter(n.i, n.j);
      result.distance = n.distance;
      fail(Verdict::kCollides, static_cast<int>(k), c,
           "segment " + std::to_string(k) + " " + Point(a) + " -> " + Point(b) +
               (n.distance == 0 ? std::string(" runs through")
                                : " passes within " + core::FormatFixed(n.distance) + " m of") +
               " the blocked cell at " + Point(c) + " (robot radius " +
               core::FormatFixed(options.inflate) + " m)");
      for (size_t r = k + 1; r < segments; ++r) result.length += core::Distance(pts[r], pts[r + 1]);
      return result;
    }
  }
  return result;
}

}  // namespace autonav::check
