// SPDX-License-Identifier: MIT
// an-render: a PNG of a map with its obstacles, plans and trajectory.
#include <optional>

#include "autonav/app/tool.h"
#include "autonav/io/files.h"
#include "autonav/io/map_io.h"
#include "autonav/io/obstacles_csv.h"
#include "autonav/io/trajectory_csv.h"
#include "autonav/render/map_renderer.h"

using autonav::core::ExitCode;

int main(int argc, char** argv) {
  autonav::app::Tool tool(
      "an-render",
      "Draw a map (white free, black occupied, grey unknown) with obstacle rectangles, plans and\n"
      "a trajectory on top, a legend and a scale bar, as a PNG. --plan may be repeated; its\n"
      "colour is one of blue, red, green, magenta, cyan, orange, black (default: in that order)\n"
      "and its label defaults to the file name.",
      "  an-render maps/environment-1.yaml --obstacles obstacles.csv --inflate 0.2 \\\n"
      "      --plan plan.csv:blue:smt --plan astar.csv:red:A* -o plan.png\n"
      "  an-render map.yaml --trajectory poses.csv -o map.png\n");
  auto& app = tool.app();
  std::string map_path, obstacles_path, trajectory_path, output;
  std::vector<std::string> plan_texts;
  autonav::render::RenderOptions options;
  app.add_option("map", map_path, "Map YAML (or MovingAI .map)")->required();
  app.add_option("--obstacles", obstacles_path, "Obstacle CSV to outline (an-analyze output)");
  app.add_option("--plan", plan_texts, "Plan CSV to draw, as FILE[:COLOR[:LABEL]]; repeatable")
      ->allow_extra_args(false);
  app.add_option("--trajectory", trajectory_path, "Trajectory CSV (t,x,y,theta) to draw");
  app.add_option("-o,--output", output, "PNG to write; - for stdout")->required();
  options.Register(app);

  return tool.Run(argc, argv, [&] {
    // Check every plan's colour before reading any file.
    std::vector<autonav::render::PlanSpec> specs;
    for (size_t k = 0; k < plan_texts.size(); ++k)
      specs.push_back(autonav::render::ParsePlanSpec(plan_texts[k], static_cast<int>(k)));
    autonav::grid::Map map = autonav::io::ReadMap(map_path);
    std::optional<autonav::core::Obstacles> obstacles;
    if (!obstacles_path.empty()) obstacles = autonav::io::ReadObstaclesFile(obstacles_path);
    std::optional<autonav::core::Trajectory> trajectory;
    if (!trajectory_path.empty()) trajectory = autonav::io::ReadTrajectoryFile(trajectory_path);

    autonav::render::Scene scene;
    scene.map = &map;
    scene.obstacles = obstacles ? &*obstacles : nullptr;
    scene.trajectory = trajectory ? &*trajectory : nullptr;
    for (const auto& spec : specs)
      scene.plans.push_back({autonav::io::ReadPlanFile(spec.path), spec.color, spec.label});
    std::vector<uint8_t> png = autonav::render::RenderPng(scene, options);

    autonav::io::OutputFile out(output);
    out.stream().write(reinterpret_cast<const char*>(png.data()),
                       static_cast<std::streamsize>(png.size()));
    out.Commit();
    autonav::core::Stats stats;
    stats.Set("bytes", static_cast<long long>(png.size()));
    stats.Set("scale", static_cast<long long>(options.ScaleFor(map.width(), map.height())));
    stats.Set("plans", static_cast<long long>(scene.plans.size()));
    stats.Set("obstacles", static_cast<long long>(obstacles ? obstacles->rects.size() : 0));
    tool.WriteStats(stats);
    tool.Info("wrote " + output + " (" + std::to_string(png.size()) + " bytes, " +
              std::to_string(options.ScaleFor(map.width(), map.height())) + " px per cell)");
    return ExitCode::kSuccess;
  });
}
