// SPDX-License-Identifier: MIT
// an-plan: classical planners on a map, or a MovingAI benchmark scenario.
#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "autonav/app/checks.h"
#include "autonav/app/tool.h"
#include "autonav/core/format.h"
#include "autonav/io/files.h"
#include "autonav/io/map_io.h"
#include "autonav/io/movingai_scen.h"
#include "autonav/io/obstacles_csv.h"
#include "autonav/plan/plan.h"
#include "autonav/plan/scenario_run.h"
#include "autonav/plan/smt_planner.h"
#include "autonav/smt/encoder.h"
#include "autonav/smt/solver.h"

using autonav::core::ExitCode;
using autonav::core::FormatFixed;
using autonav::core::UsageError;

namespace {

struct Flags {
  std::string map_path, start, goal, obstacles_path, scen_path, per_query_path;
  std::string output = "-", unknown = "obstacle";
  std::vector<std::string> params;
  double tolerance = 0.01;
  autonav::plan::PlanOptions options;
  // --algo smt
  std::string steps, explain_path;
  bool lazy = false;
  autonav::plan::SmtPlanOptions smt;

  void Register(CLI::App& app) {
    app.add_option("map", map_path, "Map YAML (or MovingAI .map); not with --scen");
    app.add_option("--start", start, "Start X,Y in metres");
    app.add_option("--goal", goal, "Goal X,Y in metres");
    app.add_option("--algo", options.algo, "Planner:" + autonav::plan::PlannerHelp())
        ->capture_default_str();
    app.add_option("--param", params, "Planner parameter KEY=VALUE (repeatable)");
    app.add_option("--connect", options.grid.connect,
                   "8 (diagonals need both orthogonal neighbours free) or 4")
        ->capture_default_str()
        ->check(CLI::IsMember({4, 8}));
    app.add_option("--inflate", options.grid.inflate, "Robot radius in metres")
        ->capture_default_str()
        ->check(autonav::app::AtLeast(0));
    app.add_option("--cell", options.grid.cell, "Map cells per node side (K x K blocks)")
        ->capture_default_str()
        ->check(autonav::app::AtLeast(1));
    app.add_option("--unknown", unknown, "How unknown cells count: obstacle or free")
        ->capture_default_str()
        ->check(CLI::IsMember({"obstacle", "free"}));
    app.add_option("--obstacles", obstacles_path, "Obstacle CSV from an-analyze (visgraph)");
    app.add_option("-o,--output", output, "Plan CSV (i,x,y); - for stdout")->capture_default_str();
    app.add_option("--scen", scen_path,
                   "Run every query of a MovingAI .scen file on its map (found beside it)");
    app.add_option("--per-query", per_query_path, "With --scen: per-query CSV report");
    app.add_option("--tolerance", tolerance, "With --scen: optimum tolerance")
        ->capture_default_str()
        ->check(autonav::app::AtLeast(0));
    app.add_option("--steps", steps,
                   "smt: moves M, or auto for the smallest M with a plan (default auto)");
    app.add_option("--max-step", smt.max_step, "smt: each move is shorter than this per axis (m)");
    app.add_option("--encoding", smt.encoding, "smt: an-encode --encoding")->capture_default_str();
    app.add_option("--solver", smt.solver, "smt: z3 (built-in) or a solver command (an-solve)")
        ->capture_default_str();
    app.add_option("--timeout", smt.timeout, "smt: seconds per solver query; 0 or inf for none")
        ->capture_default_str()
        ->check(autonav::app::TimeLimit());
    app.add_option("--keep-formulas", smt.keep_formulas,
                   "smt: write every formula and response tried into this directory");
    app.add_option("--objective", smt.objective,
                   "smt: none, or length: the minimal M's plan of least length (z3's OMT)")
        ->capture_default_str()
        ->check(CLI::IsMember({"none", "length"}));
    app.add_option("--metric", smt.metric, "smt: --objective length's metric: euclid, l1, linf")
        ->capture_default_str()
        ->check(CLI::IsMember({"euclid", "l1", "linf"}));
    app.add_flag("--lazy", lazy, "smt: encode only obstacles near the path, add those hit");
    app.add_option("--explain", explain_path,
                   "smt: when there is no plan, the unsat core's obstacles as an obstacle CSV");
  }
};

std::string Point(autonav::core::Vec2 p) {
  return "(" + FormatFixed(p.x) + ", " + FormatFixed(p.y) + ")";
}

ExitCode RunScenario(const autonav::app::Tool& tool, const Flags& f) {
  if (!f.map_path.empty() || !f.start.empty() || !f.goal.empty() || !f.obstacles_path.empty() ||
      f.options.grid.inflate != 0 || f.options.grid.cell != 1) {
    throw UsageError(
        "--scen runs on the raw grid of the scenario's map: no MAP, --start, --goal, "
        "--inflate, --cell or --obstacles");
  }
  autonav::plan::ScenarioOptions options;
  options.algo = f.options.algo;
  options.params = autonav::app::ParamPairs(f.params);
  options.connect = f.options.grid.connect;
  options.tolerance = f.tolerance;
  autonav::plan::ConfigurePlanner(options.algo, options.params);  // fail before reading
  autonav::io::Scenario scenario = autonav::io::ReadMovingAiScenFile(f.scen_path);
  std::string map_path = autonav::io::ScenarioMapPath(f.scen_path, scenario);
  autonav::grid::Map map = autonav::io::ReadMap(map_path, tool.max_cells());
  auto report = autonav::plan::RunScenario(options, scenario, map, map_path);
  if (!f.per_query_path.empty()) {
    autonav::io::OutputFile out(f.per_query_path);
    autonav::io::WriteScenResults(out.stream(), report.results);
    out.Commit();
  }
  autonav::core::Stats stats;
  stats.Set("scenario", f.scen_path);
  autonav::plan::AddScenarioStats(report, &stats);
  tool.WriteStats(stats);
  tool.Info(options.algo + " on " + f.scen_path + ": " + autonav::plan::ScenarioSummary(report));
  return report.solved == report.queries ? ExitCode::kSuccess : ExitCode::kNegative;
}

// --algo smt: the planner with its string options, on the map itself.
ExitCode RunSmt(const autonav::app::Tool& tool, Flags& f) {
  namespace plan = autonav::plan;
  if (!f.obstacles_path.empty()) {
    throw UsageError("smt analyses the map itself (an-analyze --method cover): no --obstacles");
  }
  if (f.options.grid.cell != 1 || f.options.grid.connect != 8) {
    throw UsageError("smt plans in the plane: no --cell or --connect");
  }
  if (f.map_path.empty()) throw UsageError("a MAP is required");
  plan::SmtPlanner planner(f.smt);
  for (const auto& [key, value] : f.options.params) planner.params().Set("smt", key, value);
  plan::SmtPlanOptions& o = planner.options();
  if (f.lazy) o.lazy = 1;
  if (!f.steps.empty() && f.steps != "auto") {
    double m;
    if (!autonav::core::ParseDouble(f.steps, &m) || m < 1 || m != std::floor(m) || m > 100000) {
      throw UsageError("--steps: expected auto or a whole number of moves from 1 to 100000, got '" +
                       f.steps + "'");
    }
    o.steps = m;
  }
  if (!(o.max_step > 0)) throw UsageError("--algo smt needs --max-step V > 0 (metres per move)");
  autonav::smt::MakeEncoder(o.encoding);  // an unknown name fails before any input is read
  autonav::smt::SplitCommand(o.solver);   // so does a malformed solver command
  if (o.objective != "none" && o.solver != "z3") {
    throw UsageError("--objective length needs the built-in z3 (OMT minimize), not --solver " +
                     o.solver);
  }
  o.map_name = f.map_path;
  autonav::grid::Map map = autonav::io::ReadMap(f.map_path, tool.max_cells());
  auto t0 = std::chrono::steady_clock::now();
  planner.SetMap(map, f.options.grid.inflate, f.options.grid.unknown_blocks);
  double build_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  t0 = std::chrono::steady_clock::now();
  plan::RunResult run;
  run.result = planner.Solve({f.options.start, f.options.goal});
  run.time_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  run.build_us = build_us;
  run.nodes = planner.graph_nodes();
  run.edges = planner.graph_edges();
  const plan::SmtReport& report = planner.report();
  autonav::core::Stats stats;
  plan::AddRunStats(f.options, run, &stats);
  plan::AddSmtStats(report, &stats);
  tool.WriteStats(stats);
  const plan::PlanResult& r = run.result;
  if (r.status == plan::Status::kNoPath) {
    if (!f.explain_path.empty()) {
      autonav::io::OutputFile out(f.explain_path);
      autonav::io::WriteObstacles(out.stream(), plan::CoreObstacles(planner));
      out.Commit();
    }
    std::cerr << tool.name() << ": " << report.explanation << "\n";
    return ExitCode::kNegative;
  }
  if (report.check != "valid") {
    std::cerr << tool.name() << ": the plan fails an-check: " << report.check << "\n";
    return ExitCode::kNegative;
  }
  autonav::io::OutputFile out(f.output);
  autonav::io::WritePlan(out.stream(), r.plan);
  out.Commit();
  std::string minimal =
      f.steps.empty() || f.steps == "auto"
          ? (report.steps == report.lower_bound ? " (minimal: the lower bound)"
             : report.minimal ? " (minimal: " + std::to_string(report.steps - 1) + " steps unsat)"
                              : " (not proved minimal: a smaller M timed out)")
          : "";
  std::string lazy = o.lazy ? ", lazy: " + std::to_string(report.encoded) + " of " +
                                  std::to_string(report.obstacles) + " obstacles encoded after " +
                                  std::to_string(report.refinements) + " refinements"
                            : "";
  tool.Info("smt: " + std::to_string(report.steps) + " steps" + minimal + ", " +
            std::to_string(report.queries.size()) +
            (report.queries.size() == 1 ? " query" : " queries") + lazy + "; " +
            std::to_string(r.plan.points.size()) + " way-points (" +
            std::to_string(report.waypoints_before_shortcut) + " before shortcut), length " +
            FormatFixed(r.length, 3) + " m -> " + f.output);
  return ExitCode::kSuccess;
}

ExitCode RunQuery(const autonav::app::Tool& tool, Flags& f) {
  if (f.start.empty() || f.goal.empty()) throw UsageError("--start and --goal are required");
  if (f.options.algo == "smt") {
    f.options.start = autonav::app::ParsePoint(f.start, "--start");
    f.options.goal = autonav::app::ParsePoint(f.goal, "--goal");
    f.options.params = autonav::app::ParamPairs(f.params);
    f.options.grid.unknown_blocks = f.unknown == "obstacle";
    return RunSmt(tool, f);
  }
  if (!f.steps.empty() || f.smt.max_step != 0 || !f.smt.keep_formulas.empty() || f.lazy ||
      !f.explain_path.empty()) {
    throw UsageError(
        "--steps, --max-step, --keep-formulas, --lazy and --explain are for --algo smt");
  }
  f.options.start = autonav::app::ParsePoint(f.start, "--start");
  f.options.goal = autonav::app::ParsePoint(f.goal, "--goal");
  f.options.params = autonav::app::ParamPairs(f.params);
  f.options.grid.unknown_blocks = f.unknown == "obstacle";
  auto planner = autonav::plan::ConfigurePlanner(f.options.algo, f.options.params);
  if (f.map_path.empty() && !planner->uses_obstacles()) throw UsageError("a MAP is required");
  std::optional<autonav::grid::Map> map;
  std::optional<autonav::core::Obstacles> obstacles;
  if (!f.map_path.empty()) map = autonav::io::ReadMap(f.map_path, tool.max_cells());
  if (!f.obstacles_path.empty()) obstacles = autonav::io::ReadObstaclesFile(f.obstacles_path);
  autonav::plan::Inputs inputs{map ? &*map : nullptr, obstacles ? &*obstacles : nullptr};
  autonav::plan::RunResult run = autonav::plan::Run(f.options, inputs);
  const autonav::plan::PlanResult& r = run.result;
  autonav::core::Stats stats;
  autonav::plan::AddRunStats(f.options, run, &stats);
  tool.WriteStats(stats);
  using autonav::plan::Status;
  if (r.status == Status::kInvalidStart || r.status == Status::kInvalidGoal) {
    throw UsageError(r.message);
  }
  if (r.status == Status::kNoPath) {
    std::cerr << tool.name() << ": no path from " << Point(f.options.start) << " to "
              << Point(f.options.goal) << " (robot radius " << FormatFixed(f.options.grid.inflate)
              << " m, " << r.expansions << " nodes expanded)\n";
    return ExitCode::kNegative;
  }
  autonav::io::OutputFile out(f.output);
  autonav::io::WritePlan(out.stream(), r.plan);
  out.Commit();
  std::string graph = std::to_string(run.nodes) + " nodes" +
                      (run.edges >= 0 ? ", " + std::to_string(run.edges) + " edges" : "");
  tool.Info(f.options.algo + ": " + std::to_string(r.plan.points.size()) + " way-points, length " +
            FormatFixed(r.length, 3) + " m, " + std::to_string(r.expansions) + " expansions (" +
            graph + ") -> " + f.output);
  return ExitCode::kSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  autonav::app::Tool tool(
      "an-plan",
      "Plan a path with a classical planner: on the grid of a map (8-connected without corner\n"
      "cutting, the robot a disc of radius --inflate, --cell K x K cells per node) or, for\n"
      "visgraph, among the inflated obstacle rectangles. Writes the plan's turning points as the\n"
      "CSV an-check, an-render and an-sim take. With --scen, runs a MovingAI benchmark scenario\n"
      "and compares every length with the published optimum.",
      "  an-plan maps/environment-1.yaml --start 1,1 --goal 9,9 --inflate 0.2 -o plan.csv\n"
      "  an-plan maps/environment-1.yaml --start 1,1 --goal 9,9 --inflate 0.2 --algo jps -o - |"
      " an-check maps/environment-1.yaml - --inflate 0.2\n"
      "  an-plan --start 1,1 --goal 9,9 --inflate 0.2 --algo visgraph --obstacles obstacles.csv\n"
      "  an-plan --scen den011d.map.scen --algo jps --per-query den011d-jps.csv\n"
      "  an-plan maps/environment-1.yaml --algo smt --start 1,1 --goal 9,9 --inflate 0.2 "
      "--max-step 2 --steps auto --keep-formulas formulas -o plan.csv\n",
      "no path exists (nothing is written; smt: no plan with --steps, or up to max_steps, and "
      "--explain writes the unsat core's obstacles); with --scen, some query had no path",
      "smt: the solver answered unknown, timed out or crashed");
  Flags flags;
  flags.Register(tool.app());
  tool.AddMapLimit();
  return tool.Run(argc, argv, [&] {
    std::vector<autonav::io::NamedPath> inputs =
        autonav::io::MapInputPaths(flags.map_path, "the map");
    inputs.push_back({"--obstacles", flags.obstacles_path});
    inputs.push_back({"--scen", flags.scen_path});
    tool.CheckPaths(inputs, {{"-o", flags.output},
                             {"--per-query", flags.per_query_path},
                             {"--explain", flags.explain_path}});
    return flags.scen_path.empty() ? RunQuery(tool, flags) : RunScenario(tool, flags);
  });
}
