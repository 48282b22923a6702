// SPDX-License-Identifier: MIT
// an-slam: 2D lidar SLAM (local scan-to-submap matching, global pose graph with loop closure) from
// CARMEN logs to a map_server map and the robot's trajectory.
#include <unistd.h>

#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "autonav/app/checks.h"
#include "autonav/app/tool.h"
#include "autonav/core/format.h"
#include "autonav/io/carmen_log.h"
#include "autonav/io/files.h"
#include "autonav/io/map_io.h"
#include "autonav/io/scan_log.h"
#include "autonav/io/trajectory_csv.h"
#include "autonav/slam/run.h"
#include "autonav/slam/slam_params.h"

using autonav::core::ExitCode;
using autonav::core::FormatFixed;

namespace {

struct Flags {
  std::vector<std::string> logs;
  std::string output, trajectory, poses;
  double resolution = 0.05, max_dt = 0.05;
  std::vector<std::string> params;
  bool strict = false;
  int threads = 0;
};

void SetParams(const Flags& f, autonav::slam::SlamOptions* options) {
  options->local.resolution = options->map.resolution = options->refinement.resolution =
      f.resolution;
  options->threads = f.threads;
  for (const auto& [name, value] : autonav::app::ParamPairs(f.params))
    autonav::slam::SetSlamParam(options, name, value);
}

std::vector<autonav::core::LaserScan> ReadLogs(const autonav::app::Tool& tool, const Flags& f) {
  std::vector<autonav::core::LaserScan> scans;
  for (const std::string& path : f.logs) {
    autonav::io::ScanLog log = autonav::io::ReadScanLog(path);
    const std::string warning =
        autonav::io::LogEndWarning(path, log.truncated_data, log.lines, log.truncated_line);
    if (!warning.empty()) tool.Warn(warning);
    if (log.scans.empty()) throw autonav::core::InputError(path, 0, "no laser scans in the log");
    autonav::slam::AppendRun(&scans, std::move(log.scans));
  }
  return scans;
}

}  // namespace

int main(int argc, char** argv) {
  autonav::app::Tool tool(
      "an-slam",
      "Build an occupancy map from lidar scans and odometry (CARMEN logs, .gz read as is), in the\n"
      "manner of Cartographer: each scan is matched against the active submap (a coarse-to-fine\n"
      "correlative search on the submap's likelihood field around the odometry prediction, then a\n"
      "point-to-line polish) and inserted into two overlapping probability-grid submaps; a pose\n"
      "graph of scans and submaps gets loop closures from branch-and-bound matching and is\n"
      "optimised with a Huber loss. The map is drawn from every scan at its optimised pose, and\n"
      "checked against itself: each place seen on two passes must look alike on both (the verdict\n"
      "line; --strict). A log without odometry is mapped by scan matching alone. Several logs are\n"
      "consecutive parts of one run. With --poses the scans are mapped at known poses instead.",
      "  an-slam intel.clf.gz -o intel.yaml --trajectory intel-poses.csv --stats slam.json\n"
      "  an-slam intel.clf.gz -o intel.yaml --strict || echo 'the map failed its check'\n"
      "  an-slam intel.clf.gz --poses intel-truth.csv -o intel-reference.yaml\n"
      "  an-render intel.yaml --trajectory intel-poses.csv -o intel.png\n",
      "with --strict: the map failed its own check, INCONSISTENT (written all the same)");
  auto& app = tool.app();
  Flags f;
  app.add_option("logs", f.logs, "CARMEN logs of one run, in order")->required();
  app.add_option("-o,--output", f.output, "Map YAML to write (the PGM goes beside it)")->required();
  app.add_option("--trajectory", f.trajectory, "Trajectory CSV to write: t,x,y,theta per scan");
  app.add_option("--resolution", f.resolution, "Map and submap cell size, m")
      ->capture_default_str()
      ->check(autonav::app::Within(0.005, 10.0));
  app.add_option("--poses", f.poses, "Trajectory CSV of known robot poses: map with them, no SLAM");
  app.add_option("--max-dt", f.max_dt, "With --poses: largest scan-to-pose time difference, s")
      ->capture_default_str()
      ->check(autonav::app::AtLeast(0));
  app.add_option("--threads", f.threads,
                 "Threads for loop closure, refinement and the check (0: all); the result is the "
                 "same for any count")
      ->capture_default_str()
      ->check(autonav::app::Within(0, 1024));
  app.add_flag(
      "--strict", f.strict,
      "Exit 1 when the map fails its own check (INCONSISTENT: its passes through one place "
      "disagree; DOUBTFUL only warns); the map and trajectory are written all the same");
  app.add_option("--param", f.params,
                 "Tuning parameter NAME=VALUE (repeatable):" + autonav::slam::SlamParamHelp());

  return tool.Run(argc, argv, [&] {
    std::vector<autonav::io::NamedPath> inputs{{"--poses", f.poses}};
    for (const std::string& log : f.logs) inputs.push_back({"the log " + log, log});
    tool.CheckPaths(inputs, {{"-o", f.output},
                             {"the map image of -o", autonav::io::MapImagePath(f.output)},
                             {"--trajectory", f.trajectory}});
    autonav::slam::SlamOptions options;
    SetParams(f, &options);
    std::vector<autonav::core::LaserScan> scans = ReadLogs(tool, f);
    // Opened before the work, committed after the map: a path that cannot be written fails
    // first and leaves no map behind.
    std::optional<autonav::io::OutputFile> trajectory;
    if (!f.trajectory.empty()) trajectory.emplace(f.trajectory);
    autonav::slam::SlamResult result;
    if (!f.poses.empty()) {
      result = autonav::slam::MapWithKnownPoses(scans, autonav::io::ReadTrajectoryFile(f.poses),
                                                f.poses, f.max_dt, options);
      if (result.unmatched_scans > 0)
        tool.Warn(std::to_string(result.unmatched_scans) + " scans have no pose in " + f.poses);
    } else {
      const bool show = !tool.quiet() && isatty(STDERR_FILENO);
      result = autonav::slam::RunSlam(scans, options, [&](size_t done, size_t total) {
        if (show) std::cerr << "\ran-slam: scan " << done << "/" << total << std::flush;
      });
      if (show) std::cerr << "\n";
      if (result.no_odometry)
        tool.Warn(
            "the log carries no odometry (every scan at the same pose): mapped by scan "
            "matching alone, from a constant-velocity guess");
    }
    if (trajectory) autonav::io::WriteTrajectory(trajectory->stream(), result.trajectory);
    autonav::io::WriteMap(f.output, result.map);
    if (trajectory) trajectory->Commit();
    tool.WriteStats(result.stats);
    tool.Info(std::to_string(scans.size()) + " scans -> " + f.output + ": " +
              std::to_string(result.map.width()) + " x " + std::to_string(result.map.height()) +
              " cells at " + FormatFixed(f.resolution) + " m");
    if (!f.poses.empty()) return ExitCode::kSuccess;
    if (result.check.consistent) {
      // A jump away from the odometry leaves the map consistent but asks for a look.
      if (result.check.jumps > 0)
        tool.Warn("check: " + result.check.Verdict());
      else
        tool.Info("check: " + result.check.Verdict());
      return ExitCode::kSuccess;
    }
    tool.Warn("check: " + result.check.Verdict());
    return f.strict && result.check.failed() ? ExitCode::kNegative : ExitCode::kSuccess;
  });
}
