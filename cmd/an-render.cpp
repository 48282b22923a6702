// SPDX-License-Identifier: MIT
// an-render: a PNG of a map with its obstacles, plans and trajectory.
#include <optional>

#include "autonav/app/tool.h"
#include "autonav/io/files.h"
#include "autonav/io/map_io.h"
#include "autonav/io/obstacles_csv.h"
#include "autonav/io/particles_csv.h"
#include "autonav/io/trajectory_csv.h"
#include "autonav/render/map_renderer.h"

using autonav::core::ExitCode;

namespace {

// --trajectory FILE[:COLOR[:LABEL]], with the errors naming --trajectory.
autonav::render::PlanSpec TrajectorySpec(const std::string& text, int index) {
  const size_t c1 = text.find(':');
  if (c1 == 0 || text.empty()) {
    throw autonav::core::UsageError("--trajectory: expected FILE[:COLOR[:LABEL]], got '" + text +
                                    "'");
  }
  if (c1 != std::string::npos) {
    const size_t c2 = text.find(':', c1 + 1);
    const std::string color = text.substr(c1 + 1, c2 == std::string::npos ? c2 : c2 - c1 - 1);
    if (!color.empty()) autonav::render::ParseColor(color, "--trajectory");
  }
  return autonav::render::ParsePlanSpec(text, index);
}

}  // namespace

int main(int argc, char** argv) {
  autonav::app::Tool tool(
      "an-render",
      "Draw a map (white free, black occupied, grey unknown) with obstacle rectangles, plans and\n"
      "trajectories and particle clouds on top, a legend and a scale bar, as a PNG. --plan and\n"
      "--trajectory may be repeated; a colour is one of blue, red, green, magenta, cyan, orange,\n"
      "black (default: in that order) and a label defaults to the file name. A single\n"
      "--trajectory FILE without a colour is drawn thin and grey.",
      "  an-render maps/environment-1.yaml --obstacles obstacles.csv --inflate 0.2 \\\n"
      "      --plan plan.csv:blue:smt --plan astar.csv:red:A* -o plan.png\n"
      "  an-render map.yaml --trajectory poses.csv -o map.png\n"
      "  an-render map.yaml --obstacles obstacles.csv --highlight why.csv -o unsat.png\n"
      "  an-render map.yaml --trajectory truth.csv:green:truth --trajectory poses.csv:red:amcl \\\n"
      "      --particles cloud.csv -o localize.png\n");
  auto& app = tool.app();
  std::string map_path, obstacles_path, highlight_path, particles_path, output;
  std::vector<std::string> plan_texts, trajectory_texts;
  autonav::render::RenderOptions options;
  app.add_option("map", map_path, "Map YAML (or MovingAI .map)")->required();
  app.add_option("--obstacles", obstacles_path, "Obstacle CSV to outline (an-analyze output)");
  app.add_option("--highlight", highlight_path,
                 "Obstacle CSV to fill in red, e.g. an-plan --explain's unsat-core obstacles");
  app.add_option("--plan", plan_texts, "Plan CSV to draw, as FILE[:COLOR[:LABEL]]; repeatable")
      ->allow_extra_args(false);
  app.add_option("--trajectory", trajectory_texts,
                 "Trajectory CSV (t,x,y,theta) to draw, as FILE[:COLOR[:LABEL]]; repeatable")
      ->allow_extra_args(false);
  app.add_option("--particles", particles_path,
                 "Particle CSV (t,x,y,theta,weight, an-localize --particles-out): every cloud");
  app.add_option("-o,--output", output, "PNG to write; - for stdout")->required();
  options.Register(app);
  tool.AddMapLimit();

  return tool.Run(argc, argv, [&] {
    // Check every plan's colour before reading any file.
    std::vector<autonav::render::PlanSpec> specs;
    for (size_t k = 0; k < plan_texts.size(); ++k)
      specs.push_back(autonav::render::ParsePlanSpec(plan_texts[k], static_cast<int>(k)));
    std::vector<autonav::render::PlanSpec> trajectory_specs;
    for (size_t k = 0; k < trajectory_texts.size(); ++k)
      trajectory_specs.push_back(TrajectorySpec(trajectory_texts[k], static_cast<int>(k)));
    std::vector<autonav::io::NamedPath> inputs = autonav::io::MapInputPaths(map_path, "the map");
    inputs.push_back({"--obstacles", obstacles_path});
    inputs.push_back({"--highlight", highlight_path});
    inputs.push_back({"--particles", particles_path});
    for (const auto& spec : specs) inputs.push_back({"--plan", spec.path});
    for (const auto& spec : trajectory_specs) inputs.push_back({"--trajectory", spec.path});
    tool.CheckPaths(inputs, {{"-o", output}});
    autonav::grid::Map map = autonav::io::ReadMap(map_path, tool.max_cells());
    std::optional<autonav::core::Obstacles> obstacles;
    if (!obstacles_path.empty()) obstacles = autonav::io::ReadObstaclesFile(obstacles_path);
    autonav::render::Scene scene;
    scene.map = &map;
    scene.obstacles = obstacles ? &*obstacles : nullptr;
    std::optional<autonav::core::Obstacles> highlight;
    if (!highlight_path.empty()) highlight = autonav::io::ReadObstaclesFile(highlight_path);
    scene.highlight = highlight ? &*highlight : nullptr;
    for (size_t k = 0; k < trajectory_specs.size(); ++k) {
      autonav::render::TrajectoryLayer layer;
      layer.trajectory = autonav::io::ReadTrajectoryFile(trajectory_specs[k].path);
      // The single plain form keeps its old look: thin, grey, "trajectory".
      if (trajectory_specs.size() > 1 || trajectory_texts[k].find(':') != std::string::npos) {
        layer.color = autonav::render::ParseColor(trajectory_specs[k].color, "--trajectory");
        layer.width = 2;
        layer.label = trajectory_specs[k].label;
      }
      scene.trajectories.push_back(std::move(layer));
    }
    if (!particles_path.empty()) {
      for (auto& cloud : autonav::io::ReadParticlesFile(particles_path)) {
        scene.particles.push_back({std::move(cloud.poses), std::move(cloud.weights)});
      }
    }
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
    stats.Set("trajectories", static_cast<long long>(scene.trajectories.size()));
    stats.Set("particle_clouds", static_cast<long long>(scene.particles.size()));
    tool.WriteStats(stats);
    tool.Info("wrote " + output + " (" + std::to_string(png.size()) + " bytes, " +
              std::to_string(options.ScaleFor(map.width(), map.height())) + " px per cell)");
    return ExitCode::kSuccess;
  });
}
