// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "autonav/plan/grid_search.h"
#include "autonav/plan/planner.h"

namespace autonav::plan {

// The shared frame of the planners that search the grid: Setup() keeps the graph, Solve()
// locates start and goal (invalid ones become kInvalidStart / kInvalidGoal), runs Search() and
// turns the node path into the plan.
class GridPlanner : public Planner {
 public:
  void Setup(const Environment& env) override;
  PlanResult Solve(const Query& query) override;
  long long graph_nodes() const override { return graph_->free_nodes(); }
  long long graph_edges() const override { return graph_->edges(); }

 protected:
  // Searches from start to goal; fills `path` (start first) and the counters, false when the
  // goal is unreachable.
  virtual bool Search(NodeId start, NodeId goal, std::vector<NodeId>* path,
                      SearchCounters* counters) = 0;
  // Whether the path is any-angle (no step count).
  virtual bool any_angle() const { return false; }
  const GridGraph& graph() const { return *graph_; }
  bool eight_connected() const { return graph_->options().connect == 8; }

  SearchSpace space_;
  OpenList open_{&space_};

 private:
  const GridGraph* graph_ = nullptr;
};

// The fewest moves between two free nodes under the graph's connectivity (an A* with unit move
// costs, independent of the bfs planner it checks); -1 when unreachable.
long long FewestSteps(const GridGraph& graph, NodeId start, NodeId goal);

}  // namespace autonav::plan
