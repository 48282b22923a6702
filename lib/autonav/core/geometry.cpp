// SPDX-License-Identifier: MIT
#include "autonav/core/geometry.h"

namespace autonav::core {
namespace {

// True when segments [p, q] and [u, v] intersect (including touching).
bool SegmentsIntersect(Vec2 p, Vec2 q, Vec2 u, Vec2 v) {
  auto cross = [](Vec2 o, Vec2 a, Vec2 b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  double d1 = cross(u, v, p), d2 = cross(u, v, q), d3 = cross(p, q, u), d4 = cross(p, q, v);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  auto on = [](Vec2 o, Vec2 a, Vec2 b) {  // b on segment [o, a], given collinear
    return std::min(o.x, a.x) <= b.x && b.x <= std::max(o.x, a.x) && std::min(o.y, a.y) <= b.y &&
           b.y <= std::max(o.y, a.y);
  };
  return (d1 == 0 && on(u, v, p)) || (d2 == 0 && on(u, v, q)) || (d3 == 0 && on(p, q, u)) ||
         (d4 == 0 && on(p, q, v));
}

}  // namespace

double SegmentRectDistance(Vec2 a, Vec2 b, const Rect& r) {
  if (r.Contains(a) || r.Contains(b)) return 0;
  Vec2 c[4] = {{r.xmin, r.ymin}, {r.xmax, r.ymin}, {r.xmax, r.ymax}, {r.xmin, r.ymax}};
  double best = PointSegmentDistance(a, c[0], c[1]);
  for (int k = 0; k < 4; ++k) {
    Vec2 u = c[k], v = c[(k + 1) % 4];
    if (SegmentsIntersect(a, b, u, v)) return 0;
    best = std::min({best, PointSegmentDistance(a, u, v), PointSegmentDistance(b, u, v),
                     PointSegmentDistance(u, a, b)});
  }
  return best;
}

}  // namespace autonav::core
