// SPDX-License-Identifier: MIT
// Jump point search (Harabor and Grastien) for 8-connected grids without corner cutting.
//
// The pruning rules differ from the classic corner-cutting JPS. A diagonal move needs both
// orthogonal neighbours free, so a node reached diagonally has no forced neighbours: its
// successors are the two straight directions and the diagonal. A node reached by a straight move
// east has a forced neighbour north when the cell north of it is free but the cell north of its
// predecessor is blocked (then north and north-east must be searched from it); likewise south.
// Straight jumps scan 64 cells per word (BitRows); a diagonal jump steps one cell at a time and
// stops where one of its two straight scans finds a jump point.
#include <cstdlib>

#include "autonav/core/error.h"
#include "autonav/plan/bit_rows.h"
#include "autonav/plan/grid_planner.h"

namespace autonav::plan {
namespace {

int Sign(int v) { return (v > 0) - (v < 0); }

class JpsPlanner : public GridPlanner {
 public:
  std::string name() const override { return "jps"; }

  void Setup(const Environment& env) override {
    GridPlanner::Setup(env);
    if (!eight_connected()) {
      throw core::UsageError("jps needs the 8-connected grid (--connect 8); use astar for 4");
    }
    rows_ = BitRows(graph(), false);
    columns_ = BitRows(graph(), true);
  }

 protected:
  bool Search(NodeId start, NodeId goal, std::vector<NodeId>* path,
              SearchCounters* counters) override;

 private:
  bool Free(int x, int y) const { return graph().free_data()[graph().Id(x, y)] != 0; }
  // Straight jumps along a row (dx = +-1) or a column (dy = +-1) from (x, y), not counting it:
  // the coordinate of the first jump point, or -1 when the scan dies at an obstacle first.
  int JumpX(int x, int y, int dx) const;
  int JumpY(int x, int y, int dy) const;
  // A jump in direction (dx, dy) from (x, y); false when it dies.
  bool Jump(int x, int y, int dx, int dy, int* jx, int* jy) const;
  // The directions to search from (x, y), reached from its parent in direction (dx, dy), or all
  // legal ones at the start (dx = dy = 0). Returns their count.
  int Directions(int x, int y, int dx, int dy, int (*out)[2]) const;
  void Relax(NodeId from, double g, int x, int y, int jx, int jy, const OctileHeuristic& h);

  BitRows rows_;
  BitRows columns_;
  int goal_x_ = 0;
  int goal_y_ = 0;
};

int JpsPlanner::JumpX(int x, int y, int dx) const {
  bool blocked;
  int stop = dx > 0 ? rows_.ScanUp(y + 1, x + 1, &blocked) - 1
                    : rows_.ScanDown(y + 1, x + 1, &blocked) - 1;
  if (goal_y_ == y && (goal_x_ - x) * dx > 0 && (stop - goal_x_) * dx >= 0) return goal_x_;
  return blocked ? -1 : stop;
}

int JpsPlanner::JumpY(int x, int y, int dy) const {
  bool blocked;
  int stop = dy > 0 ? columns_.ScanUp(x + 1, y + 1, &blocked) - 1
                    : columns_.ScanDown(x + 1, y + 1, &blocked) - 1;
  if (goal_x_ == x && (goal_y_ - y) * dy > 0 && (stop - goal_y_) * dy >= 0) return goal_y_;
  return blocked ? -1 : stop;
}

bool JpsPlanner::Jump(int x, int y, int dx, int dy, int* jx, int* jy) const {
  if (dy == 0) {
    *jx = JumpX(x, y, dx);
    *jy = y;
    return *jx >= 0;
  }
  if (dx == 0) {
    *jx = x;
    *jy = JumpY(x, y, dy);
    return *jy >= 0;
  }
  while (Free(x + dx, y) && Free(x, y + dy) && Free(x + dx, y + dy)) {
    x += dx;
    y += dy;
    if ((x == goal_x_ && y == goal_y_) || JumpX(x, y, dx) >= 0 || JumpY(x, y, dy) >= 0) {
      *jx = x;
      *jy = y;
      return true;
    }
  }
  return false;
}

int JpsPlanner::Directions(int x, int y, int dx, int dy, int (*out)[2]) const {
  int n = 0;
  auto add = [&](int a, int b) {
    out[n][0] = a;
    out[n][1] = b;
    ++n;
  };
  if (dx == 0 && dy == 0) {
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        if (a != 0 || b != 0) add(a, b);
  } else if (dx != 0 && dy != 0) {
    add(dx, 0);
    add(0, dy);
    add(dx, dy);
  } else if (dy == 0) {
    add(dx, 0);
    for (int side : {-1, 1}) {
      if (Free(x, y + side) && !Free(x - dx, y + side)) {
        add(0, side);
        add(dx, side);
      }
    }
  } else {
    add(0, dy);
    for (int side : {-1, 1}) {
      if (Free(x + side, y) && !Free(x + side, y - dy)) {
        add(side, 0);
        add(side, dy);
      }
    }
  }
  return n;
}

void JpsPlanner::Relax(NodeId from, double g, int x, int y, int jx, int jy,
                       const OctileHeuristic& h) {
  const int run = std::max(std::abs(jx - x), std::abs(jy - y));
  const double ng = g + (jx != x && jy != y ? kSqrt2 * run : run);
  const NodeId next = graph().Id(jx, jy);
  if (!space_.Seen(next)) {
    space_.Reach(next, ng, from);
    open_.Push(ng + h(next), ng, next);
    return;
  }
  SearchSpace::Node& n = space_[next];
  if (ng < n.g && !space_.Closed(next)) {
    n.g = ng;
    n.parent = from;
    open_.Push(ng + h(next), ng, next);
  }
}

bool JpsPlanner::Search(NodeId start, NodeId goal, std::vector<NodeId>* path,
                        SearchCounters* counters) {
  const GridGraph& g = graph();
  goal_x_ = g.X(goal);
  goal_y_ = g.Y(goal);
  OctileHeuristic h(g, goal);
  space_.NewSearch(g.padded_size());
  open_.Clear();
  space_.Reach(start, 0, SearchSpace::kNone);
  open_.Push(h(start), 0, start);
  int dirs[8][2];
  NodeId id;
  while (open_.Pop(&id)) {
    ++counters->expansions;
    if (id == goal) {
      *path = space_.PathTo(goal);
      return true;
    }
    const int x = g.X(id), y = g.Y(id);
    int dx = 0, dy = 0;
    if (space_[id].parent != SearchSpace::kNone) {
      dx = Sign(x - g.X(space_[id].parent));
      dy = Sign(y - g.Y(space_[id].parent));
    }
    const double gid = space_[id].g;
    const int n = Directions(x, y, dx, dy, dirs);
    for (int k = 0; k < n; ++k) {
      int jx, jy;
      ++counters->generated;
      if (Jump(x, y, dirs[k][0], dirs[k][1], &jx, &jy)) Relax(id, gid, x, y, jx, jy, h);
    }
  }
  return false;
}

}  // namespace

std::unique_ptr<Planner> MakeJpsPlanner() { return std::make_unique<JpsPlanner>(); }

}  // namespace autonav::plan
