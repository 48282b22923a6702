// SPDX-License-Identifier: MIT
// The planners that are one grid search each: bfs, dijkstra and astar.
#include "autonav/core/error.h"
#include "autonav/plan/grid_planner.h"
#include "autonav/plan/path.h"

namespace autonav::plan {

void GridPlanner::Setup(const Environment& env) {
  if (env.grid == nullptr) throw core::UsageError(name() + " needs a map");
  graph_ = env.grid;
  space_.NewSearch(graph_->padded_size());  // allocate (and fault in) the memory once, here
}

PlanResult GridPlanner::Solve(const Query& query) {
  PlanResult result;
  NodeId start, goal;
  if (!LocateEndpoint(*graph_, query.start, "start", &start, &result.message)) {
    result.status = Status::kInvalidStart;
    return result;
  }
  if (!LocateEndpoint(*graph_, query.goal, "goal", &goal, &result.message)) {
    result.status = Status::kInvalidGoal;
    return result;
  }
  std::vector<NodeId> path;
  SearchCounters counters;
  bool found = Search(start, goal, &path, &counters);
  result.expansions = counters.expansions;
  result.generated = counters.generated;
  if (!found) {
    result.status = Status::kNoPath;
    return result;
  }
  FinishGridPlan(*graph_, path, query, any_angle(), &result);
  return result;
}

long long FewestSteps(const GridGraph& graph, NodeId start, NodeId goal) {
  SearchSpace space;
  OpenList open(&space);
  SearchCounters counters;
  bool found =
      graph.options().connect == 8
          ? BestFirstSearch(start, goal, ChebyshevHeuristic(graph, goal),
                            EightConnected(graph, 1.0), graph.padded_size(), &space, &open,
                            &counters)
          : BestFirstSearch(start, goal, ManhattanHeuristic(graph, goal), FourConnected(graph),
                            graph.padded_size(), &space, &open, &counters);
  return found ? static_cast<long long>(space[goal].g + 0.5) : -1;
}

namespace {

// Unit steps, first-in first-out.
class BfsPlanner : public GridPlanner {
 public:
  std::string name() const override { return "bfs"; }

 protected:
  bool Search(NodeId start, NodeId goal, std::vector<NodeId>* path,
              SearchCounters* counters) override {
    bool found = eight_connected()
                     ? BreadthFirstSearch(start, goal, EightConnected(graph(), 1.0),
                                          graph().padded_size(), &space_, &queue_, counters)
                     : BreadthFirstSearch(start, goal, FourConnected(graph()),
                                          graph().padded_size(), &space_, &queue_, counters);
    if (found) *path = space_.PathTo(goal);
    return found;
  }

 private:
  std::vector<NodeId> queue_;
};

// Uniform-cost search; stops when the goal is expanded.
class DijkstraPlanner : public GridPlanner {
 public:
  std::string name() const override { return "dijkstra"; }

 protected:
  bool Search(NodeId start, NodeId goal, std::vector<NodeId>* path,
              SearchCounters* counters) override {
    ZeroHeuristic h(graph(), goal);
    bool found = eight_connected()
                     ? BestFirstSearch(start, goal, h, EightConnected(graph()),
                                       graph().padded_size(), &space_, &open_, counters)
                     : BestFirstSearch(start, goal, h, FourConnected(graph()),
                                       graph().padded_size(), &space_, &open_, counters);
    if (found) *path = space_.PathTo(goal);
    return found;
  }
};

// A* with the octile (8-connected) or Manhattan (4-connected) heuristic times `weight`.
class AStarPlanner : public GridPlanner {
 public:
  AStarPlanner() {
    params_.Declare("weight", &weight_, 1, "heuristic multiplier; > 1 is faster, not optimal");
  }
  std::string name() const override { return "astar"; }

 protected:
  bool Search(NodeId start, NodeId goal, std::vector<NodeId>* path,
              SearchCounters* counters) override {
    bool found = eight_connected()
                     ? BestFirstSearch(start, goal, OctileHeuristic(graph(), goal, weight_),
                                       EightConnected(graph()), graph().padded_size(), &space_,
                                       &open_, counters)
                     : BestFirstSearch(start, goal, ManhattanHeuristic(graph(), goal, weight_),
                                       FourConnected(graph()), graph().padded_size(), &space_,
                                       &open_, counters);
    if (found) *path = space_.PathTo(goal);
    return found;
  }

 private:
  double weight_ = 1;
};

}  // namespace

std::unique_ptr<Planner> MakeBfsPlanner() { return std::make_unique<BfsPlanner>(); }
std::unique_ptr<Planner> MakeDijkstraPlanner() { return std::make_unique<DijkstraPlanner>(); }
std::unique_ptr<Planner> MakeAStarPlanner() { return std::make_unique<AStarPlanner>(); }

}  // namespace autonav::plan
