// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "autonav/core/stats.h"
#include "autonav/grid/map.h"
#include "autonav/io/movingai_scen.h"

namespace autonav::plan {

// A MovingAI benchmark run: every query of a scenario on its raw map (no inflation, one node
// per cell, 8-connected unless told), each length compared with the published optimum.
struct ScenarioOptions {
  std::string algo = "astar";
  std::vector<std::pair<std::string, std::string>> params;
  int connect = 8;
  double tolerance = 0.01;  // MovingAI rounds its optima
};

struct ScenarioReport {
  std::string algo;
  std::vector<io::ScenResult> results;
  long long queries = 0;
  long long solved = 0;
  long long optimal = 0;        // length within tolerance of the optimum
  long long fewest_steps = -1;  // bfs: queries whose step count is the minimum
  double mean_ratio = 0;        // mean length / optimum over solved queries
  double total_us = 0;          // search time summed over queries
  long long total_expanded = 0;
  double mean_us() const { return queries ? total_us / queries : 0; }
  double mean_expanded() const { return queries ? double(total_expanded) / queries : 0; }
};

// Throws core::InputError (naming `source` and the query's line) unless the query is for a map
// of `map`'s size and its start and goal are free cells of it. `map_name` names the map.
void CheckScenQuery(const io::ScenQuery& q, const grid::Map& map, const std::string& source,
                    const std::string& map_name);

// Runs the scenario on `map` (its MovingAI grid, `map_name` for messages). A query whose size,
// start or goal does not fit the map is a core::InputError naming the scenario line. bfs is also
// checked against an independent fewest-steps search (not timed).
ScenarioReport RunScenario(const ScenarioOptions& options, const io::Scenario& scenario,
                           const grid::Map& map, const std::string& map_name);

// "queries=780 optimal=780 mean_ratio=1 mean_us=12.3 mean_expanded=456.7" (bfs adds
// fewest_steps=...).
std::string ScenarioSummary(const ScenarioReport& report);
void AddScenarioStats(const ScenarioReport& report, core::Stats* stats);

}  // namespace autonav::plan
