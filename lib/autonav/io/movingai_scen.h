// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace autonav::io {

// One query of a MovingAI scenario file: a start and a goal cell in MovingAI coordinates (x the
// column, y the row counted from the TOP, (0, 0) the top-left cell) and the optimal octile length
// without corner cutting, as the benchmark publishes it (rounded).
struct ScenQuery {
  int bucket = 0;
  std::string map;  // the map column as written, e.g. maps/dao/den011d.map
  int map_width = 0;
  int map_height = 0;
  int start_x = 0;
  int start_y = 0;
  int goal_x = 0;
  int goal_y = 0;
  double optimum = 0;
  int line = 0;  // line number in the scenario file, for messages
};

// A MovingAI `.scen` file: an optional "version 1" line, then one tab-separated query per line:
// bucket, map, map width, map height, start x, start y, goal x, goal y, optimal length.
struct Scenario {
  std::string source;
  std::vector<ScenQuery> queries;
};

// Reads a scenario; every error names `source` and the line (wrong field count, non-numbers,
// negative coordinates, a map column that changes between lines).
Scenario ReadMovingAiScen(std::istream& in, const std::string& source);
Scenario ReadMovingAiScenFile(const std::string& path);

// The map a scenario runs on: the base name of its map column, in the scenario file's folder
// (maps/dao/den011d.map next to data/den011d.map.scen gives data/den011d.map).
std::string ScenarioMapPath(const std::string& scen_path, const Scenario& scenario);

// What an-plan --scen measured on one query, as one row of the --per-query CSV.
struct ScenResult {
  int query = 0;  // 0-based index in the scenario
  const ScenQuery* source = nullptr;
  std::string status;        // solved, no-path, invalid-start, invalid-goal
  double length = 0;         // cells
  long long steps = -1;      // grid moves of the returned path (-1: not a grid path)
  long long min_steps = -1;  // bfs only: the fewest moves, from an independent search
  long long expansions = 0;
  long long generated = 0;
  bool optimal = false;  // |length - optimum| <= tolerance (bfs: steps == min_steps)
  double time_us = 0;
};

// Writes the per-query CSV: header `query,line,bucket,start_x,start_y,goal_x,goal_y,optimum,
// status,length,steps,min_steps,expansions,generated,optimal,time_us`. time_us is a wall-clock
// measurement, so this is a report, not a deterministic artifact (it is the last column, so
// `cut -d, -f1-15` gives the deterministic part).
void WriteScenResults(std::ostream& out, const std::vector<ScenResult>& results);

}  // namespace autonav::io
