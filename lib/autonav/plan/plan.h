// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "autonav/core/obstacles.h"
#include "autonav/core/stats.h"
#include "autonav/grid/map.h"
#include "autonav/plan/grid_graph.h"
#include "autonav/plan/planner.h"

namespace autonav::plan {

// One an-plan query: which planner with which parameters, on which grid, from where to where.
struct PlanOptions {
  std::string algo = "astar";
  std::vector<std::pair<std::string, std::string>> params;  // --param key=value, in order
  GridOptions grid;
  core::Vec2 start;
  core::Vec2 goal;
};

// What the planners read. Grid planners need the map; visgraph needs the obstacles and takes
// its bounds from the map, else from the obstacles' "# bounds=" line.
struct Inputs {
  const grid::Map* map = nullptr;
  const core::Obstacles* obstacles = nullptr;
};

struct RunResult {
  PlanResult result;
  long long nodes = 0;  // free grid nodes (visgraph: corner nodes + start + goal)
  long long edges = 0;  // directed grid edges (visgraph: -1, found lazily)
  double build_us = 0;  // building the grid (inflation) or the corner nodes
  double time_us = 0;   // the search itself
};

// The planner called `algo` with its parameters set; core::UsageError on an unknown name, key
// or a bad value.
std::unique_ptr<Planner> ConfigurePlanner(
    const std::string& algo, const std::vector<std::pair<std::string, std::string>>& params);

// The plan stage's entry point: builds what the planner searches, runs one query and times it.
// Throws core::UsageError when an input the planner needs is missing.
RunResult Run(const PlanOptions& options, const Inputs& inputs);

// --stats entries: algo, status, inflate, connect, cell, nodes, edges, expansions, generated,
// length, steps, waypoints, build_us, time_us.
void AddRunStats(const PlanOptions& options, const RunResult& run, core::Stats* stats);

}  // namespace autonav::plan
