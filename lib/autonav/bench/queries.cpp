// SPDX-License-Identifier: MIT
#include "autonav/bench/queries.h"

#include <tuple>

#include "autonav/core/error.h"
#include "autonav/core/format.h"
#include "autonav/io/map_io.h"
#include "autonav/io/movingai_scen.h"
#include "autonav/io/pairs_file.h"
#include "autonav/plan/grid_graph.h"
#include "autonav/plan/scenario_run.h"
#include "autonav/sim/random.h"

namespace autonav::bench {
namespace {

// Connected regions of the free nodes (4-neighbours: without corner cutting, an 8-connected
// grid joins exactly the nodes that 4-neighbour steps join). -1 for blocked nodes.
std::vector<int> Regions(const plan::GridGraph& g) {
  static constexpr int kDx[4] = {1, -1, 0, 0}, kDy[4] = {0, 0, 1, -1};
  std::vector<int> region(static_cast<size_t>(g.width()) * g.height(), -1);
  auto index = [&](int x, int y) { return static_cast<size_t>(y) * g.width() + x; };
  std::vector<std::pair<int, int>> stack;
  int next = 0;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (!g.Free(x, y) || region[index(x, y)] >= 0) continue;
      region[index(x, y)] = next;
      stack.assign(1, {x, y});
      while (!stack.empty()) {
        auto [cx, cy] = stack.back();
        stack.pop_back();
        for (int k = 0; k < 4; ++k) {
          int nx = cx + kDx[k], ny = cy + kDy[k];
          if (!g.Free(nx, ny) || region[index(nx, ny)] >= 0) continue;
          region[index(nx, ny)] = next;
          stack.push_back({nx, ny});
        }
      }
      ++next;
    }
  }
  return region;
}

}  // namespace

std::vector<BenchQuery> ScenarioQueries(const std::string& scen_path, const std::string& map_path,
                                        long long max_cells) {
  io::Scenario scenario = io::ReadMovingAiScenFile(scen_path);
  std::string map_name = map_path.empty() ? io::ScenarioMapPath(scen_path, scenario) : map_path;
  grid::Map map = io::ReadMap(map_name, max_cells);
  std::vector<BenchQuery> queries;
  for (const io::ScenQuery& q : scenario.queries) {
    plan::CheckScenQuery(q, map, scenario.source, map_name);
    BenchQuery b;
    b.map = map_name;
    b.id = std::to_string(queries.size());
    b.start = map.CellCenter(q.start_x, map.height() - 1 - q.start_y);
    b.goal = map.CellCenter(q.goal_x, map.height() - 1 - q.goal_y);
    b.optimum = q.optimum;
    queries.push_back(b);
  }
  return queries;
}

std::vector<BenchQuery> PairsQueries(const std::string& path) {
  std::vector<BenchQuery> queries;
  for (const io::PairsQuery& p : io::ReadPairsFile(path)) {
    BenchQuery q;
    q.id = p.name;
    q.map = p.map;
    q.start = p.start;
    q.goal = p.goal;
    q.max_step = p.max_step;
    q.inflate = p.inflate;
    queries.push_back(q);
  }
  return queries;
}

std::vector<BenchQuery> RandomQueries(const std::string& map_path, int count, uint64_t seed,
                                      double inflate, long long max_cells) {
  grid::Map map = io::ReadMap(map_path, max_cells);
  plan::GridOptions options;
  options.inflate = inflate;
  plan::GridGraph graph(map, options);
  std::vector<int> region = Regions(graph);
  std::vector<std::pair<int, int>> free;
  for (int y = 0; y < graph.height(); ++y) {
    for (int x = 0; x < graph.width(); ++x) {
      if (graph.Free(x, y)) free.push_back({x, y});
    }
  }
  auto region_of = [&](std::pair<int, int> n) {
    return region[static_cast<size_t>(n.second) * graph.width() + n.first];
  };
  sim::Random rng(seed);
  auto draw = [&] { return free[static_cast<size_t>(rng.Uniform() * free.size())]; };
  std::vector<BenchQuery> queries;
  for (long long tries = 0;
       free.size() >= 2 && static_cast<int>(queries.size()) < count && tries < 1000LL * count;
       ++tries) {
    std::pair<int, int> s = draw(), g = draw();
    if (s == g || region_of(s) != region_of(g)) continue;
    BenchQuery q;
    q.map = map_path;
    q.id = "r" + std::to_string(seed) + "-" + std::to_string(queries.size() + 1);
    q.start = graph.NodePoint(s.first, s.second);
    q.goal = graph.NodePoint(g.first, g.second);
    q.inflate = inflate;
    queries.push_back(q);
  }
  if (static_cast<int>(queries.size()) < count) {
    throw core::InputError(map_path, 0,
                           "found no two connected free cells for a robot of radius " +
                               core::FormatFixed(inflate) + " m");
  }
  return queries;
}

}  // namespace autonav::bench
