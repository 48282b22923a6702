// SPDX-License-Identifier: MIT
#include "autonav/plan/path.h"

#include <cstdlib>

#include "autonav/core/format.h"

namespace autonav::plan {
namespace {

std::string Point(core::Vec2 p) {
  return "(" + core::FormatFixed(p.x) + ", " + core::FormatFixed(p.y) + ")";
}

// Keeps the nodes where the direction changes; collinearity is decided on integer node coordinates.
std::vector<NodeId> TurningNodes(const GridGraph& graph, const std::vector<NodeId>& path) {
  std::vector<NodeId> out;
  for (size_t k = 0; k < path.size(); ++k) {
    if (k == 0 || k + 1 == path.size()) {
      out.push_back(path[k]);
      continue;
    }
    long long ax = graph.X(path[k]) - graph.X(out.back()),
              ay = graph.Y(path[k]) - graph.Y(out.back());
    long long bx = graph.X(path[k + 1]) - graph.X(path[k]),
              by = graph.Y(path[k + 1]) - graph.Y(path[k]);
    bool straight_on = ax * by - ay * bx == 0 && ax * bx + ay * by > 0;
    if (!straight_on) out.push_back(path[k]);
  }
  return out;
}

}  // namespace

bool LocateEndpoint(const GridGraph& graph, core::Vec2 p, const std::string& what, NodeId* id,
                    std::string* message) {
  const double r = graph.options().inflate;
  int x, y;
  if (!graph.NodeAt(p, &x, &y)) {
    core::Rect b = graph.map().Bounds();
    *message =
        what + " " + Point(p) + " lies outside the map [" + core::FormatFixed(b.xmin) + ", " +
        core::FormatFixed(b.xmax) + "] x [" + core::FormatFixed(b.ymin) + ", " +
        core::FormatFixed(b.ymax) + "]" +
        (graph.options().cell > 1 ? " or in its strip that fills no whole --cell block" : "");
    return false;
  }
  if (!graph.clearance().PointClear(p, r)) {
    std::string cell = graph.clearance().DescribeNearestBlocked(p, r);
    *message = r > 0 ? what + " " + Point(p) + " is closer than the robot radius " +
                           core::FormatFixed(r) + " m to " + cell
                     : what + " " + Point(p) + " lies in (or on the edge of) " + cell;
    return false;
  }
  *id = graph.Id(x, y);
  if (!graph.Free(*id)) {
    core::Vec2 c = graph.NodePoint(x, y);
    *message =
        what + " " + Point(p) + " lies in a blocked cell of the inflated grid: " +
        (graph.options().cell > 1 ? "its " + std::to_string(graph.options().cell) + "x" +
                                        std::to_string(graph.options().cell) + " block holds a cell"
                                  : "the cell centre " + Point(c)) +
        " within the robot radius " + core::FormatFixed(r) + " m of an obstacle";
    return false;
  }
  return true;
}

double PlanLength(const core::Plan& plan) {
  double length = 0;
  for (size_t k = 1; k < plan.points.size(); ++k) {
    length += core::Distance(plan.points[k - 1], plan.points[k]);
  }
  return length;
}

void FinishGridPlan(const GridGraph& graph, const std::vector<NodeId>& path, const Query& query,
                    bool any_angle, PlanResult* result) {
  const Clearance& clearance = graph.clearance();
  const double r = graph.options().inflate;
  result->steps = any_angle ? -1 : 0;
  for (size_t k = 1; k < path.size() && !any_angle; ++k) {
    result->steps += std::max(std::abs(graph.X(path[k]) - graph.X(path[k - 1])),
                              std::abs(graph.Y(path[k]) - graph.Y(path[k - 1])));
  }
  std::vector<core::Vec2> pts;
  for (NodeId id : TurningNodes(graph, path))
    pts.push_back(graph.NodePoint(graph.X(id), graph.Y(id)));
  // The start joins its node point (so every optimal planner gives the same length), or, when
  // that short segment is not clear, the next turning point.
  const core::Vec2 s = query.start, g = query.goal;
  if (!(s == pts.front())) {
    if (clearance.SegmentClear(s, pts.front(), r)) {
      pts.insert(pts.begin(), s);
    } else if (pts.size() >= 2 && clearance.SegmentClear(s, pts[1], r)) {
      pts.front() = s;
    } else {
      result->status = Status::kInvalidStart;
      result->message = "start " + Point(s) + " cannot reach its node point " + Point(pts.front()) +
                        " clear of obstacles";
      return;
    }
  }
  if (!(g == pts.back())) {
    if (clearance.SegmentClear(pts.back(), g, r)) {
      pts.push_back(g);
    } else if (pts.size() >= 2 && clearance.SegmentClear(pts[pts.size() - 2], g, r)) {
      pts.back() = g;
    } else {
      result->status = Status::kInvalidGoal;
      result->message = "goal " + Point(g) + " cannot be reached from its node point " +
                        Point(pts.back()) + " clear of obstacles";
      return;
    }
  }
  // Start and goal in one node: the path may come back to where it began.
  if (pts.size() == 3 && pts[0] == pts[2]) pts.resize(1);
  if (pts.size() == 2 && pts[0] == pts[1]) pts.pop_back();
  result->plan.points = std::move(pts);
  result->length = PlanLength(result->plan);
  result->status = Status::kSolved;
}

}  // namespace autonav::plan
