// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "autonav/core/geometry.h"
#include "autonav/core/obstacles.h"
#include "autonav/plan/grid_graph.h"

namespace autonav::plan {

// Expected outcomes of a query (failures of the input itself are exceptions).
enum class Status { kSolved, kNoPath, kInvalidStart, kInvalidGoal };
std::string StatusName(Status status);  // solved, no-path, invalid-start, invalid-goal

struct Query {
  core::Vec2 start;  // world metres
  core::Vec2 goal;
};

struct PlanResult {
  Status status = Status::kNoPath;
  core::Plan plan;           // when solved: start, turning points, goal (world metres)
  double length = 0;         // metres along the plan
  long long steps = -1;      // grid moves of the node path; -1 for any-angle planners
  long long expansions = 0;  // nodes taken from the open list
  long long generated = 0;   // successors looked at
  std::string message;       // why the start or goal is invalid
};

// What a planner searches: grid planners use `grid`, visgraph uses `obstacles` inflated by
// `inflate` and keeps its way-points inside `bounds`.
struct Environment {
  const GridGraph* grid = nullptr;
  const core::Obstacles* obstacles = nullptr;
  core::Rect bounds;
  double inflate = 0;
};

// String-settable numeric parameters of a planner (OMPL's ParamSet, reduced to what we need):
// `--param weight=1.5`. An unknown key or a bad value is a core::UsageError naming the choices.
class ParamSet {
 public:
  void Declare(std::string name, double* value, double min, std::string description);
  void Set(const std::string& owner, const std::string& key, const std::string& value);
  // "weight=1 (h multiplier, >= 1)", one per line; "" when there are none.
  std::string Describe() const;

 private:
  struct Param {
    std::string name;
    double* value;
    double min;
    std::string description;
  };
  std::vector<Param> params_;
};

// One path planning algorithm, chosen by name. Setup() prepares for many queries on one
// environment (JPS builds bit rows, visgraph its corner nodes); Solve() answers one query and
// reuses the memory of the previous ones. A planner is not thread-safe; use one per thread.
class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  // Whether it plans among obstacle rectangles (visgraph) instead of on the grid.
  virtual bool uses_obstacles() const { return false; }
  // The size of the graph it searches after Setup(); edges are -1 when found lazily.
  virtual long long graph_nodes() const = 0;
  virtual long long graph_edges() const = 0;
  virtual void Setup(const Environment& env) = 0;
  virtual PlanResult Solve(const Query& query) = 0;
  ParamSet& params() { return params_; }

 protected:
  ParamSet params_;
};

// The planner called `name` (bfs, dijkstra, astar, jps, theta, visgraph); a core::UsageError
// listing the valid names otherwise.
std::unique_ptr<Planner> MakePlanner(const std::string& name);
std::vector<std::string> PlannerNames();
// One line per planner for --help: "astar: A* with the octile heuristic; weight=1 ...".
std::string PlannerHelp();

// The registered planners' factories.
std::unique_ptr<Planner> MakeBfsPlanner();
std::unique_ptr<Planner> MakeDijkstraPlanner();
std::unique_ptr<Planner> MakeAStarPlanner();
std::unique_ptr<Planner> MakeJpsPlanner();
std::unique_ptr<Planner> MakeThetaStarPlanner();
std::unique_ptr<Planner> MakeVisibilityGraphPlanner();

}  // namespace autonav::plan
