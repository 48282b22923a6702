// SPDX-License-Identifier: MIT
#include "autonav/plan/plan.h"

#include <chrono>

#include "autonav/core/error.h"

namespace autonav::plan {
namespace {

double MicrosSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::unique_ptr<Planner> ConfigurePlanner(
    const std::string& algo, const std::vector<std::pair<std::string, std::string>>& params) {
  std::unique_ptr<Planner> planner = MakePlanner(algo);
  for (const auto& [key, value] : params) planner->params().Set(algo, key, value);
  return planner;
}

RunResult Run(const PlanOptions& options, const Inputs& inputs) {
  std::unique_ptr<Planner> planner = ConfigurePlanner(options.algo, options.params);
  RunResult run;
  Environment env;
  std::unique_ptr<GridGraph> graph;
  auto t0 = std::chrono::steady_clock::now();
  if (planner->uses_obstacles()) {
    if (inputs.obstacles == nullptr) {
      throw core::UsageError(options.algo + " needs --obstacles FILE (an-analyze's rectangles)");
    }
    if (inputs.map != nullptr) {
      env.bounds = inputs.map->Bounds();
    } else if (inputs.obstacles->bounds) {
      env.bounds = *inputs.obstacles->bounds;
    } else {
      throw core::UsageError(options.algo +
                             " needs the map or a '# bounds=' line in the obstacles file");
    }
    env.obstacles = inputs.obstacles;
    env.inflate = options.grid.inflate;
  } else {
    if (inputs.map == nullptr) throw core::UsageError(options.algo + " needs a map");
    graph = std::make_unique<GridGraph>(*inputs.map, options.grid);
    env.grid = graph.get();
  }
  planner->Setup(env);
  run.build_us = MicrosSince(t0);
  run.nodes = planner->graph_nodes();
  run.edges = planner->graph_edges();
  t0 = std::chrono::steady_clock::now();
  run.result = planner->Solve({options.start, options.goal});
  run.time_us = MicrosSince(t0);
  return run;
}

void AddRunStats(const PlanOptions& options, const RunResult& run, core::Stats* stats) {
  const PlanResult& r = run.result;
  stats->Set("algo", options.algo);
  stats->Set("status", StatusName(r.status));
  stats->Set("inflate", options.grid.inflate);
  stats->Set("connect", static_cast<long long>(options.grid.connect));
  stats->Set("cell", static_cast<long long>(options.grid.cell));
  stats->Set("nodes", run.nodes);
  stats->Set("edges", run.edges);
  stats->Set("expansions", r.expansions);
  stats->Set("generated", r.generated);
  stats->Set("length", r.length);
  stats->Set("steps", r.steps);
  stats->Set("waypoints", static_cast<long long>(r.plan.points.size()));
  stats->Set("build_us", run.build_us);
  stats->Set("time_us", run.time_us);
}

}  // namespace autonav::plan
