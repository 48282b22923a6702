// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "autonav/core/geometry.h"
#include "autonav/io/grid_limit.h"

namespace autonav::bench {

// A start and a goal on a map, from one of the query sources of `an-bench jobs`.
struct BenchQuery {
  std::string map;
  std::string id;
  core::Vec2 start;  // world metres
  core::Vec2 goal;
  std::optional<double> optimum;   // the scenario's published optimal length
  double inflate = 0;              // robot radius the query is meant for
  std::optional<double> max_step;  // smt's move limit, when the source gives one
};

// Every query of a MovingAI scenario, on `map_path` ("" for the map beside the scenario, as
// an-plan --scen finds it): cell centres in world metres (1 m cells, x = column + 0.5, y =
// height - row - 0.5), the raw grid (inflate 0), ids 0, 1, ... in file order. The map is read to
// check that each query fits it; a query that does not is a core::InputError naming its line.
std::vector<BenchQuery> ScenarioQueries(const std::string& scen_path, const std::string& map_path,
                                        long long max_cells = io::kDefaultMaxCells);

// The queries of a pairs file of bench/ (io::ReadPairsFile: every malformed line and a file
// without queries are core::InputErrors), ids the pairs' names; `steps` is not used.
std::vector<BenchQuery> PairsQueries(const std::string& path);

// `count` seeded queries on the map at `map_path`: start and goal drawn uniformly from the free
// nodes of its grid for a robot of radius `inflate` (an-plan's default grid), redrawn until both
// lie in one connected region; ids r<seed>-1, r<seed>-2, ... A map without two connected free
// nodes is a core::InputError. Maps of more than `max_cells` cells are refused (io::ReadMap).
std::vector<BenchQuery> RandomQueries(const std::string& map_path, int count, uint64_t seed,
                                      double inflate, long long max_cells = io::kDefaultMaxCells);

}  // namespace autonav::bench
