// SPDX-License-Identifier: MIT
// an-analyze: the Map-Analyzer, occupancy grid to obstacle rectangles.
#include <chrono>

#include "autonav/analyze/map_analyzer.h"
#include "autonav/app/tool.h"
#include "autonav/core/format.h"
#include "autonav/io/files.h"
#include "autonav/io/map_io.h"
#include "autonav/io/obstacles_csv.h"

using autonav::core::ExitCode;

int main(int argc, char** argv) {
  autonav::app::Tool tool(
      "an-analyze",
      "Turn the blocked cells of a map into axis-aligned obstacle rectangles (metres, before\n"
      "inflation) for an-encode. The default method covers the blocked cells exactly; 'bbox' is\n"
      "the paper's one box per connected component. The CSV's comments record the method, the\n"
      "map and its bounds.",
      "  an-analyze maps/environment-1.yaml -o obstacles.csv\n"
      "  an-analyze maps/environment-2.yaml --method bbox --unknown free -o - | head\n"
      "  an-analyze map.yaml --max-overcover 0.1 --stats analyze.json -o obstacles.csv\n");
  auto& app = tool.app();
  std::string map_path, output = "-";
  autonav::analyze::AnalyzeOptions options;
  app.add_option("map", map_path, "Map YAML (or MovingAI .map)")->required();
  app.add_option("-o,--output", output, "Obstacle CSV to write; - for stdout")
      ->capture_default_str();
  options.Register(app);
  tool.AddMapLimit();

  return tool.Run(argc, argv, [&] {
    tool.CheckPaths(autonav::io::MapInputPaths(map_path, "the map"), {{"-o", output}});
    auto started = std::chrono::steady_clock::now();
    options.Validate();
    autonav::grid::Map map = autonav::io::ReadMap(map_path, tool.max_cells());
    autonav::analyze::AnalyzeResult result = autonav::analyze::Analyze(map, options, map_path);
    autonav::io::OutputFile out(output);
    autonav::io::WriteObstacles(out.stream(), result.obstacles);
    out.Commit();
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

    autonav::core::Stats stats;
    stats.Set("method", options.method);
    stats.Set("unknown", options.unknown);
    stats.Set("max_overcover", options.max_overcover);
    stats.Set("cells", map.CellCount());
    result.AddTo(&stats);
    stats.Set("seconds", seconds);
    tool.WriteStats(stats);
    tool.Info(result.Summary(options.method) + ", " + autonav::core::FormatFixed(seconds, 3) +
              " s");
    return ExitCode::kSuccess;
  });
}
