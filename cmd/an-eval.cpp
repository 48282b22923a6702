// SPDX-License-Identifier: MIT
// an-eval: accuracy of an estimated trajectory (ATE, RPE, convergence) or occupancy map
// (occupied-cell precision, recall, F1) against the truth.
#include <iostream>
#include <optional>

#include "autonav/app/checks.h"
#include "autonav/app/tool.h"
#include "autonav/core/format.h"
#include "autonav/eval/eval_options.h"
#include "autonav/eval/eval_output.h"
#include "autonav/eval/scan_consistency.h"
#include "autonav/io/carmen_log.h"
#include "autonav/io/files.h"
#include "autonav/io/map_io.h"
#include "autonav/io/scan_log.h"
#include "autonav/io/trajectory_csv.h"

using autonav::core::ExitCode;
namespace eval = autonav::eval;
namespace io = autonav::io;

namespace {

struct Flags {
  std::string estimate, truth, output, transform_out;
  eval::TrajectoryEvalOptions traj;
  eval::TrajectoryFlags traj_flags;
  eval::MapEvalOptions map;
  eval::MapFlags map_flags;
  eval::ScanConsistencyOptions scans;
};

// The summary line on stdout and the same values as --stats JSON.
void Report(const autonav::app::Tool& tool, const autonav::core::Stats& stats) {
  std::cout << eval::SummaryLine(stats) << "\n";
  tool.WriteStats(stats);
}

ExitCode Trajectory(const autonav::app::Tool& tool, Flags& f) {
  f.traj_flags.Finish();
  if (f.output == "-" || f.transform_out == "-") {
    throw autonav::core::UsageError("-o and --transform-out need a file: stdout holds the summary");
  }
  autonav::core::Trajectory estimate = io::ReadTrajectoryFile(f.estimate);
  autonav::core::Trajectory truth = io::ReadTrajectoryFile(f.truth);
  eval::TrajectoryEval e = eval::EvaluateTrajectory(estimate, truth, f.traj, {f.estimate, f.truth});
  // Both files open before either is committed: one that cannot be written leaves neither.
  std::optional<io::OutputFile> out, transform_out;
  if (!f.output.empty()) out.emplace(f.output);
  if (!f.transform_out.empty()) transform_out.emplace(f.transform_out);
  if (out) eval::WritePoseErrors(out->stream(), e);
  if (transform_out) eval::WriteTransform(transform_out->stream(), e.transform);
  if (out) out->Commit();
  if (transform_out) transform_out->Commit();
  if (e.unmatched > 0) {
    tool.Warn(std::to_string(e.unmatched) + " of " + std::to_string(estimate.poses.size()) +
              " poses of " + f.estimate + " have no truth pose within --max-dt " +
              autonav::core::FormatFixed(f.traj.max_dt) + " s and are left out");
  }
  Report(tool, eval::TrajectoryStats(e));
  return ExitCode::kSuccess;
}

ExitCode Map(const autonav::app::Tool& tool, Flags& f) {
  f.map_flags.Finish();
  autonav::grid::Map estimate = io::ReadMap(f.estimate, tool.max_cells());
  autonav::grid::Map truth = io::ReadMap(f.truth, tool.max_cells());
  Report(tool, eval::MapStats(eval::EvaluateMap(estimate, truth, f.map, {f.estimate, f.truth})));
  return ExitCode::kSuccess;
}

ExitCode Scans(const autonav::app::Tool& tool, Flags& f) {
  if (f.scans.neighbours < 1) throw autonav::core::UsageError("--neighbours must be at least 1");
  if (!(f.scans.resolution > 0)) throw autonav::core::UsageError("--resolution must be positive");
  if (f.scans.revisits < 0) throw autonav::core::UsageError("--revisits must be >= 0");
  if (!(f.scans.revisit_radius > 0))
    throw autonav::core::UsageError("--revisit-radius must be positive");
  if (!(f.scans.max_dt >= 0)) throw autonav::core::UsageError("--max-dt must be >= 0");
  io::ScanLog log = io::ReadScanLog(f.estimate);
  const std::string warning =
      io::LogEndWarning(f.estimate, log.truncated_data, log.lines, log.truncated_line);
  if (!warning.empty()) tool.Warn(warning);
  if (log.scans.empty())
    throw autonav::core::InputError(f.estimate, 0, "no laser scans in the log");
  if (f.output == "-") throw autonav::core::UsageError("-o needs a file: stdout holds the summary");
  autonav::core::Trajectory trajectory = io::ReadTrajectoryFile(f.truth);
  eval::ScanConsistency c = eval::EvaluateScanConsistency(log.scans, trajectory, f.scans, f.truth);
  if (!f.output.empty()) {
    io::OutputFile out(f.output);
    io::WriteTrajectory(out.stream(), c.corrected);
    out.Commit();
  }
  if (c.unmatched > 0) {
    tool.Warn(std::to_string(c.unmatched) + " of " + std::to_string(log.scans.size()) +
              " scans of " + f.estimate + " have no pose in " + f.truth + " within --max-dt");
  }
  Report(tool, eval::ScanConsistencyStats(c, f.scans));
  return ExitCode::kSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  autonav::app::Tool tool(
      "an-eval",
      "Measure how accurate an estimate is against the truth, as one line of key=value pairs on\n"
      "stdout (the same values with --stats FILE as JSON; docs/eval.md defines every key):\n"
      "traj: absolute and relative pose errors and the time to convergence of a trajectory;\n"
      "map: occupied-cell precision, recall and F1 of an occupancy map against the world map;\n"
      "scans: how well a trajectory agrees with its own scans, without truth (a reference's "
      "noise).\n"
      "`an-eval SUBCOMMAND --help` lists its options.",
      "  an-eval traj slam.csv truth.csv --transform-out align.txt -o errors.csv\n"
      "  an-eval traj poses.csv truth.csv --align none --converged 0.3,10\n"
      "  an-eval map slam.yaml maps/environment-1.yaml --transform \"$(cat align.txt)\"\n"
      "  an-eval map slam.yaml maps/environment-1.yaml --align slam.csv truth.csv\n"
      "  an-eval scans intel.clf.gz intel-truth.csv\n");
  CLI::App& app = tool.app();
  app.require_subcommand(1, 1);
  app.fallthrough();
  Flags f;
  CLI::App* traj = app.add_subcommand("traj", "Pose errors of a trajectory against the truth");
  traj->add_option("estimate", f.estimate, "Estimated trajectory CSV (t,x,y,theta)")->required();
  traj->add_option("truth", f.truth, "True trajectory CSV (t,x,y,theta)")->required();
  traj->add_option("-o,--output", f.output,
                   "Per-pose CSV: t,err_trans,err_rot_deg and the aligned estimate x,y,theta");
  traj->add_option("--transform-out", f.transform_out,
                   "Write the alignment X,Y,THETA (estimate frame to truth frame) to this file");
  f.traj_flags.Register(traj, &f.traj);

  CLI::App* map = app.add_subcommand("map", "Occupied-cell accuracy of a map against the truth");
  map->add_option("estimate", f.estimate, "Estimated map YAML (or MovingAI .map)")->required();
  map->add_option("truth", f.truth, "True world map YAML (or MovingAI .map)")->required();
  f.map_flags.Register(map, &f.map);
  tool.AddMapLimit(map);

  CLI::App* scans = app.add_subcommand(
      "scans",
      "Self-consistency of a trajectory with its scans: each scan refined against its "
      "neighbours' map");
  scans->add_option("log", f.estimate, "CARMEN log (.gz read as is)")->required();
  scans->add_option("trajectory", f.truth, "Trajectory CSV (t,x,y,theta) of the log's scans")
      ->required();
  scans->add_option("--neighbours", f.scans.neighbours, "Scans on each side that form the map")
      ->capture_default_str();
  scans->add_option("-o,--output", f.output,
                    "Trajectory CSV of every evaluated scan at the pose its refinement asks for");
  scans
      ->add_option("--revisits", f.scans.revisits,
                   "N > 0: refine against the other visits instead (scans more than N apart in "
                   "log order within --revisit-radius)")
      ->capture_default_str();
  scans
      ->add_option("--revisit-radius", f.scans.revisit_radius,
                   "Revisits: farthest pose of another visit's scan, m")
      ->capture_default_str();
  scans->add_option("--resolution", f.scans.resolution, "Cell size of the neighbours' map, m")
      ->capture_default_str()
      ->check(autonav::app::Within(0.005, 10));  // an-slam's range: a finer grid never ends
  scans->add_option("--max-dt", f.scans.max_dt, "Scan time to trajectory pose, s")
      ->capture_default_str();

  return tool.Run(argc, argv, [&] {
    tool.CheckPaths({{"the estimate", f.estimate}, {"the truth", f.truth}},
                    {{"-o", f.output}, {"--transform-out", f.transform_out}});
    if (traj->parsed()) return Trajectory(tool, f);
    if (scans->parsed()) return Scans(tool, f);
    return Map(tool, f);
  });
}
