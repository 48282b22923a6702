// SPDX-License-Identifier: MIT
#include "autonav/plan/scenario_run.h"

#include <chrono>
#include <cmath>
#include <tuple>

#include "autonav/core/error.h"
#include "autonav/core/format.h"
#include "autonav/plan/grid_planner.h"
#include "autonav/plan/plan.h"

namespace autonav::plan {
namespace {

// MovingAI counts rows from the top; the grid counts them from the bottom.
int GridRow(const grid::Map& map, int y) { return map.height() - 1 - y; }

// One timed query; bfs is also checked against the fewest steps (outside the timing).
io::ScenResult RunQuery(Planner& planner, const GridGraph& graph, const io::ScenQuery& q,
                        double tolerance, bool bfs) {
  const grid::Map& map = graph.map();
  const int sj = GridRow(map, q.start_y), gj = GridRow(map, q.goal_y);
  const Query query{map.CellCenter(q.start_x, sj), map.CellCenter(q.goal_x, gj)};
  auto t0 = std::chrono::steady_clock::now();
  PlanResult r = planner.Solve(query);
  io::ScenResult row;
  row.time_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  row.source = &q;
  row.status = StatusName(r.status);
  row.length = r.length;
  row.steps = r.steps;
  row.expansions = r.expansions;
  row.generated = r.generated;
  const bool solved = r.status == Status::kSolved;
  row.optimal = solved && std::abs(r.length - q.optimum) <= tolerance;
  if (bfs) {
    row.min_steps = FewestSteps(graph, graph.Id(q.start_x, sj), graph.Id(q.goal_x, gj));
  }
  return row;
}

}  // namespace

void CheckScenQuery(const io::ScenQuery& q, const grid::Map& map, const std::string& source,
                    const std::string& map_name) {
  auto fail = [&](const std::string& what) { throw core::InputError(source, q.line, what); };
  if (q.map_width != map.width() || q.map_height != map.height()) {
    fail("query is for a " + std::to_string(q.map_width) + "x" + std::to_string(q.map_height) +
         " map but " + map_name + " is " + std::to_string(map.width()) + "x" +
         std::to_string(map.height()));
  }
  for (auto [what, x, y] :
       {std::tuple{"start", q.start_x, q.start_y}, std::tuple{"goal", q.goal_x, q.goal_y}}) {
    std::string at = std::string(what) + " (" + std::to_string(x) + ", " + std::to_string(y) + ")";
    if (x >= map.width() || y >= map.height()) fail(at + " lies outside " + map_name);
    if (map.at(x, GridRow(map, y)) != grid::Cell::kFree) fail(at + " is blocked in " + map_name);
  }
}

ScenarioReport RunScenario(const ScenarioOptions& options, const io::Scenario& scenario,
                           const grid::Map& map, const std::string& map_name) {
  for (const io::ScenQuery& q : scenario.queries) CheckScenQuery(q, map, scenario.source, map_name);
  std::unique_ptr<Planner> planner = ConfigurePlanner(options.algo, options.params);
  if (planner->uses_obstacles()) {
    throw core::UsageError(options.algo + " plans among rectangles, not on a MovingAI grid");
  }
  GridOptions grid;
  grid.connect = options.connect;
  GridGraph graph(map, grid);
  Environment env;
  env.grid = &graph;
  planner->Setup(env);

  ScenarioReport report;
  report.algo = options.algo;
  const bool bfs = options.algo == "bfs";
  if (bfs) report.fewest_steps = 0;
  double ratio_sum = 0;
  for (size_t k = 0; k < scenario.queries.size(); ++k) {
    const io::ScenQuery& q = scenario.queries[k];
    io::ScenResult row = RunQuery(*planner, graph, q, options.tolerance, bfs);
    row.query = static_cast<int>(k);
    const bool solved = row.status == StatusName(Status::kSolved);
    report.queries += 1;
    report.solved += solved;
    report.optimal += row.optimal;
    if (bfs) {  // for bfs, "optimal" in the per-query report means the fewest steps
      row.optimal = solved && row.steps == row.min_steps;
      report.fewest_steps += row.optimal;
    }
    if (solved) ratio_sum += q.optimum > 0 ? row.length / q.optimum : 1.0;
    report.total_us += row.time_us;
    report.total_expanded += row.expansions;
    report.results.push_back(row);
  }
  report.mean_ratio = report.solved ? ratio_sum / report.solved : 0;
  return report;
}

std::string ScenarioSummary(const ScenarioReport& r) {
  std::string line = "queries=" + std::to_string(r.queries);
  if (r.solved != r.queries) line += " solved=" + std::to_string(r.solved);
  if (r.fewest_steps >= 0) line += " fewest_steps=" + std::to_string(r.fewest_steps);
  line += " optimal=" + std::to_string(r.optimal) +
          " mean_ratio=" + core::FormatFixed(r.mean_ratio, 6) +
          " mean_us=" + core::FormatFixed(r.mean_us(), 1) +
          " mean_expanded=" + core::FormatFixed(r.mean_expanded(), 1);
  return line;
}

void AddScenarioStats(const ScenarioReport& r, core::Stats* stats) {
  stats->Set("algo", r.algo);
  stats->Set("queries", r.queries);
  stats->Set("solved", r.solved);
  stats->Set("optimal", r.optimal);
  if (r.fewest_steps >= 0) stats->Set("fewest_steps", r.fewest_steps);
  stats->Set("mean_ratio", r.mean_ratio);
  stats->Set("mean_expanded", r.mean_expanded());
  stats->Set("total_expanded", r.total_expanded);
  stats->Set("mean_us", r.mean_us());
  stats->Set("total_us", r.total_us);
  stats->Set("ns_per_expansion", r.total_expanded ? 1000.0 * r.total_us / r.total_expanded : 0.0);
}

}  // namespace autonav::plan
