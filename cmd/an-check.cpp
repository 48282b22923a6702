// SPDX-License-Identifier: MIT
// an-check: judges a plan against the occupancy grid itself.
#include <optional>

#include "autonav/app/checks.h"
#include "autonav/app/tool.h"
#include "autonav/check/plan_checker.h"
#include "autonav/core/format.h"
#include "autonav/io/map_io.h"
#include "autonav/io/obstacles_csv.h"

using autonav::core::ExitCode;

int main(int argc, char** argv) {
  autonav::app::Tool tool(
      "an-check",
      "Check a plan against a map: every segment swept by a disc of radius --inflate must stay\n"
      "clear of occupied (and, unless --unknown free, unknown) cells, every way-point must lie in\n"
      "the map, and the plan must start at --start and end at --goal when they are given.",
      "  an-check maps/environment-1.yaml plan.csv --inflate 0.2 --start 1,1 --goal 9,9\n",
      "the plan collides, leaves the map, or misses its start or goal (the message says where)");
  auto& app = tool.app();
  std::string map_path, plan_path, start_text, goal_text, unknown = "obstacle";
  autonav::check::CheckOptions options;
  app.add_option("map", map_path, "Map YAML (or MovingAI .map)")->required();
  app.add_option("plan", plan_path, "Plan CSV (i,x,y); - for stdin")->required();
  app.add_option("--inflate", options.inflate, "Robot radius in metres")
      ->capture_default_str()
      ->check(autonav::app::AtLeast(0));
  app.add_option("--start", start_text, "Required first way-point X,Y");
  app.add_option("--goal", goal_text, "Required last way-point X,Y");
  app.add_option("--tolerance", options.tolerance, "Start/goal tolerance in metres")
      ->capture_default_str()
      ->check(autonav::app::AtLeast(0));
  app.add_option("--unknown", unknown, "How unknown cells count: obstacle or free")
      ->capture_default_str()
      ->check(CLI::IsMember({"obstacle", "free"}));
  tool.AddMapLimit();

  return tool.Run(argc, argv, [&] {
    std::vector<autonav::io::NamedPath> inputs = autonav::io::MapInputPaths(map_path, "the map");
    inputs.push_back({"the plan", plan_path});
    tool.CheckPaths(inputs, {});
    if (!start_text.empty()) options.start = autonav::app::ParsePoint(start_text, "--start");
    if (!goal_text.empty()) options.goal = autonav::app::ParsePoint(goal_text, "--goal");
    options.unknown_blocks = unknown == "obstacle";
    autonav::grid::Map map = autonav::io::ReadMap(map_path, tool.max_cells());
    autonav::core::Plan plan = autonav::io::ReadPlanFile(plan_path);
    auto result = autonav::check::CheckPlan(map, plan, options);

    autonav::core::Stats stats;
    stats.Set("valid", result.verdict == autonav::check::Verdict::kValid);
    stats.Set("waypoints", static_cast<long long>(plan.points.size()));
    stats.Set("length", result.length);
    stats.Set("clearance", result.clearance);
    if (!result.message.empty()) stats.Set("message", result.message);
    tool.WriteStats(stats);
    if (result.verdict != autonav::check::Verdict::kValid) {
      std::cerr << "an-check: " << plan_path << ": invalid: " << result.message << "\n";
      return ExitCode::kNegative;
    }
    tool.Info("valid: " + std::to_string(plan.points.size()) + " way-points, length " +
              autonav::core::FormatFixed(result.length, 3) + " m, clearance >= " +
              autonav::core::FormatFixed(std::min(result.clearance, options.inflate + 1.0), 3) +
              " m");
    return ExitCode::kSuccess;
  });
}
