// SPDX-License-Identifier: MIT
// Theta* (Nash, Daniel, Koenig and Felner): A* whose successor may take its parent's parent
// when the straight segment between them is clear, giving any-angle paths on the grid. With
// lazy=1 it is Lazy Theta* (Nash, Koenig and Tovey): a successor takes the parent's parent on
// trust and the line of sight is checked once, when the node is expanded; if it fails, the node
// falls back to its best expanded neighbour. About one test per expansion instead of eight.
#include <algorithm>
#include <cmath>
#include <limits>

#include "autonav/plan/grid_planner.h"

namespace autonav::plan {
namespace {

class ThetaStarPlanner : public GridPlanner {
 public:
  ThetaStarPlanner() {
    params_.Declare("lazy", &lazy_, 0, "1: Lazy Theta*, one line-of-sight test per expansion");
  }
  std::string name() const override { return "theta"; }

 protected:
  bool any_angle() const override { return true; }
  bool Search(NodeId start, NodeId goal, std::vector<NodeId>* path,
              SearchCounters* counters) override {
    found_ = false;
    if (eight_connected()) {
      Run(start, goal, EightConnected(graph()), counters);
    } else {
      Run(start, goal, FourConnected(graph()), counters);
    }
    if (found_) *path = space_.PathTo(goal);
    return found_;
  }

 private:
  // Line of sight between two node points for the robot disc, exact (Clearance).
  bool Visible(NodeId a, NodeId b) const {
    const GridGraph& g = graph();
    return g.clearance().SegmentClear(g.NodePoint(g.X(a), g.Y(a)), g.NodePoint(g.X(b), g.Y(b)),
                                      g.options().inflate);
  }
  double Distance(NodeId a, NodeId b) const {
    const GridGraph& g = graph();
    const double dx = g.X(a) - g.X(b), dy = g.Y(a) - g.Y(b);
    return std::sqrt(dx * dx + dy * dy);  // std::hypot guards against overflow, slowly
  }

  template <class Expansion>
  void Run(NodeId start, NodeId goal, const Expansion& expand, SearchCounters* counters) {
    EuclideanHeuristic h(graph(), goal);
    space_.NewSearch(graph().padded_size());
    open_.Clear();
    space_.Reach(start, 0, SearchSpace::kNone);
    open_.Push(h(start), 0, start);
    NodeId id;
    while (open_.Pop(&id)) {
      ++counters->expansions;
      if (id == goal) {
        found_ = true;
        return;
      }
      if (lazy_ != 0) SetVertex(id, expand);
      const NodeId parent = space_[id].parent;
      const double g = space_[id].g;
      expand(id, [&](NodeId next, double cost) {
        ++counters->generated;
        const bool seen = space_.Seen(next);
        if (seen && space_.Closed(next)) return;
        const double old = seen ? space_[next].g : std::numeric_limits<double>::infinity();
        NodeId via = id;
        double ng = g + cost;
        if (parent != SearchSpace::kNone) {
          const double through = space_[parent].g + Distance(parent, next);
          // Neither route can improve `next`: spare the line-of-sight test.
          if (std::min(through, ng) >= old) return;
          if (through < ng && (lazy_ != 0 || Visible(parent, next))) {
            via = parent;
            ng = through;
          }
        }
        if (ng >= old) return;
        if (!seen) {
          space_.Reach(next, ng, via);
        } else {
          space_[next].g = ng;
          space_[next].parent = via;
        }
        open_.Push(ng + h(next), ng, next);
      });
    }
  }

  // Lazy Theta*: when the trusted line of sight from the parent fails, take the expanded
  // neighbour that reaches `id` best along a grid move.
  template <class Expansion>
  void SetVertex(NodeId id, const Expansion& expand) {
    SearchSpace::Node& node = space_[id];
    if (node.parent == SearchSpace::kNone || Visible(node.parent, id)) return;
    double best = std::numeric_limits<double>::infinity();
    NodeId via = SearchSpace::kNone;
    expand(id, [&](NodeId next, double cost) {
      if (!space_.Seen(next) || !space_.Closed(next)) return;
      if (space_[next].g + cost < best) {
        best = space_[next].g + cost;
        via = next;
      }
    });
    node.g = best;  // moves are symmetric, so an expanded neighbour always exists
    node.parent = via;
  }

  bool found_ = false;
  double lazy_ = 0;
};

}  // namespace

std::unique_ptr<Planner> MakeThetaStarPlanner() { return std::make_unique<ThetaStarPlanner>(); }

}  // namespace autonav::plan
