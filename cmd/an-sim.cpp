// SPDX-License-Identifier: MIT
// an-sim: a robot simulator that writes CARMEN logs (explore, follow) or puts odometry noise
// into a real log (corrupt).
#include <unistd.h>

#include <chrono>
#include <iostream>
#include <optional>

#include "autonav/app/tool.h"
#include "autonav/core/format.h"
#include "autonav/io/carmen_log.h"
#include "autonav/io/files.h"
#include "autonav/io/map_io.h"
#include "autonav/io/obstacles_csv.h"
#include "autonav/io/trajectory_csv.h"
#include "autonav/sim/sim_options.h"

using autonav::core::ExitCode;
using autonav::core::FormatFixed;
namespace sim = autonav::sim;
namespace io = autonav::io;

namespace {

struct Flags {
  std::string world, plan, log, output, truth, start;
  std::vector<std::string> params;
  sim::SimFlags explore_sim, follow_sim, corrupt_sim;
  sim::ExploreOptions explore;
  sim::FollowOptions follow;
  sim::CorruptOptions corrupt;
  CLI::App* corrupt_app = nullptr;
};

// A progress line that rewrites itself, only when stderr is a terminal: "<t> s simulated, " and
// the value times `scale` with `unit` after it.
std::function<void(double, double)> Progress(const autonav::app::Tool& tool, double scale,
                                             const char* unit) {
  if (tool.quiet() || !isatty(STDERR_FILENO)) return nullptr;
  return [scale, unit](double t, double value) {
    std::cerr << "\ran-sim: " << FormatFixed(t, 0) << " s simulated, "
              << FormatFixed(scale * value, 1) << unit << "\033[K" << std::flush;
  };
}

void EndProgress(const std::function<void(double, double)>& progress) {
  if (progress) std::cerr << "\r\033[K" << std::flush;
}

// Writes the truth trajectory (when asked for) and then commits the log.
void Commit(io::OutputFile* log, const std::string& truth_path,
            const autonav::core::Trajectory& t) {
  if (!truth_path.empty()) {
    io::OutputFile out(truth_path);
    io::WriteTrajectory(out.stream(), t);
    out.Commit();
  }
  log->Commit();
}

ExitCode Explore(const autonav::app::Tool& tool, Flags& f) {
  sim::ExploreOptions& o = f.explore;
  o.params = autonav::app::ParamPairs(f.params);
  const autonav::core::Pose2 start = sim::ParsePose(f.start, "--start");
  autonav::grid::Map world = io::ReadMap(f.world, tool.max_cells());
  o.header = "an-sim explore: world=" + f.world + " start=" + f.start + " policy=" + o.policy +
             " " + f.explore_sim.Describe() + " (poses are odometry only, never the truth)";
  o.progress = Progress(tool, 100, "% seen");
  io::OutputFile out(f.output);
  io::CarmenLogWriter log(out.stream());
  autonav::core::Trajectory truth;
  auto clock = std::chrono::steady_clock::now();
  sim::ExploreResult r = sim::Explore(o, world, start, &log, &truth);
  std::chrono::duration<double> wall = std::chrono::steady_clock::now() - clock;
  EndProgress(o.progress);
  Commit(&out, f.truth, truth);
  autonav::core::Stats stats;
  sim::AddExploreStats(o, r, &stats);
  stats.Set("wall_s", wall.count());
  tool.WriteStats(stats);
  tool.Info("explore (" + o.policy + "): " + sim::ExploreEndName(r.end) + ", coverage " +
            FormatFixed(100 * r.coverage, 1) + "% of " + FormatFixed(r.reachable_area, 2) +
            " m2 reachable free space in " + FormatFixed(r.time, 1) + " s simulated, " +
            FormatFixed(r.distance, 1) + " m driven, " + std::to_string(r.scans) + " scans -> " +
            f.output);
  if (r.end == sim::ExploreEnd::kExplored && r.coverage < o.coverage) {
    tool.Warn(
        "no reachable frontier is left: the rest of the free space lies beyond gaps the robot "
        "does not plan through (radius plus the policy's margin)");
  }
  return ExitCode::kSuccess;
}

ExitCode Follow(const autonav::app::Tool& tool, Flags& f) {
  sim::FollowOptions& o = f.follow;
  autonav::grid::Map world = io::ReadMap(f.world, tool.max_cells());
  autonav::core::Plan plan = io::ReadPlanFile(f.plan);
  o.plan_name = f.plan == "-" ? "<stdin>" : f.plan;
  const autonav::core::Pose2 start =
      f.start.empty() ? sim::PlanStart(plan) : sim::ParsePose(f.start, "--start");
  o.header = "an-sim follow: world=" + f.world + " plan=" + o.plan_name + " " +
             f.follow_sim.Describe() + " (poses are odometry only, never the truth)";
  o.progress = Progress(tool, 1, " m to the goal");
  io::OutputFile out(f.output);
  io::CarmenLogWriter log(out.stream());
  autonav::core::Trajectory truth;
  sim::FollowResult r = sim::Follow(o, world, plan, start, &log, &truth);
  EndProgress(o.progress);
  Commit(&out, f.truth, truth);
  autonav::core::Stats stats;
  sim::AddFollowStats(r, &stats);
  tool.WriteStats(stats);
  if (r.end != sim::FollowEnd::kGoal) {
    std::cerr << "an-sim: " << o.plan_name << ": " << r.message << "\n";
    return ExitCode::kNegative;
  }
  tool.Info("follow: reached the goal " + FormatFixed(r.goal_error, 3) + " m off in " +
            FormatFixed(r.time, 1) + " s, " + FormatFixed(r.distance, 2) + " m driven, " +
            "at most " + FormatFixed(r.max_deviation, 3) + " m off the plan -> " + f.output);
  return ExitCode::kSuccess;
}

ExitCode Corrupt(const autonav::app::Tool& tool, Flags& f) {
  sim::CorruptOptions& o = f.corrupt;
  std::optional<autonav::grid::Map> world;
  std::string scans = " (poses are noisy odometry only)";
  if (!f.world.empty()) {
    world.emplace(io::ReadMap(f.world, tool.max_cells()));
    o.world = &*world;
    const sim::LidarOptions& l = o.lidar;
    scans = " world=" + f.world + " range_noise=" + FormatFixed(l.range_noise) +
            " dropout=" + FormatFixed(l.dropout) +
            " max_range_prob=" + FormatFixed(l.max_range_prob) +
            " (poses are noisy odometry only; ranges simulated in the world)";
  } else {
    for (const char* flag : {"--range-noise", "--dropout", "--max-range-prob"}) {
      if (f.corrupt_app->count(flag) > 0) {
        throw autonav::core::UsageError(std::string(flag) +
                                        " needs --world (the log's own ranges are kept otherwise)");
      }
    }
  }
  io::CarmenLogInput in(f.log);
  io::CarmenLogReader reader(in.stream(), in.name());
  o.header = "an-sim corrupt: source=" + in.name() + " " + f.corrupt_sim.Describe() + scans;
  io::OutputFile out(f.output);
  io::CarmenLogWriter writer(out.stream(), "an-sim", 6);
  autonav::core::Trajectory truth;
  sim::CorruptResult r = sim::Corrupt(o, reader, writer, &truth);
  if (const std::string warning =
          io::LogEndWarning(in.name(), in.truncated(), reader.line(), reader.truncated_line());
      !warning.empty())
    tool.Warn(warning);
  Commit(&out, f.truth, truth);
  autonav::core::Stats stats;
  sim::AddCorruptStats(r, &stats);
  tool.WriteStats(stats);
  tool.Info("corrupt: " + std::to_string(r.scans) + " scans along " + FormatFixed(r.length, 1) +
            " m of reference" + (world ? ", ranges simulated in " + f.world : std::string()) +
            ", odometry ends " + FormatFixed(r.final_error, 3) + " m off -> " + f.output);
  return ExitCode::kSuccess;
}

CLI::App* Subcommand(CLI::App& app, const char* name, const char* what, Flags& f) {
  CLI::App* sub = app.add_subcommand(name, what);
  sub->add_option("-o,--output", f.output, "CARMEN log to write; - for stdout")->required();
  sub->add_option("--truth", f.truth,
                  "Trajectory CSV (t,x,y,theta): the true (corrupt: reference) pose at each scan");
  return sub;
}

}  // namespace

int main(int argc, char** argv) {
  autonav::app::Tool tool(
      "an-sim",
      "Simulate a differential-drive robot with a lidar in a world map and write what it sensed\n"
      "as a CARMEN log (FLASER and ODOM lines with odometry poses; the true poses go to --truth):\n"
      "explore the world, follow a plan, or corrupt the reference poses of a real log with noisy\n"
      "odometry (and, with --world, replay its trajectory in a known world). Deterministic for a\n"
      "given --seed. `an-sim SUBCOMMAND --help` lists its options.",
      "  an-sim explore maps/environment-1.yaml --start 1,1,0 -o run.clf --truth truth.csv\n"
      "  an-sim explore maps/environment-1.yaml --start 1,1,0 --policy random-walk -o rw.clf\n"
      "  an-plan maps/environment-1.yaml --start 1,1 --goal 9,9 --inflate 0.3 -o - |\n"
      "    an-sim follow maps/environment-1.yaml - -o drive.clf --truth truth.csv\n"
      "  an-sim corrupt $AUTONAV_DATA/carmen/intel-corrected.log.gz -o noisy.clf --truth t.csv\n"
      "  an-slam intel-corrected.log.gz --poses intel-truth.csv -o world.yaml &&\n"
      "    an-sim corrupt intel-corrected.log.gz --world world.yaml -o replay.clf --truth t.csv\n",
      "follow stopped short of the goal: a collision ahead, a stall or the time limit (the\n"
      "     message says where); the log of the drive up to there is written");
  CLI::App& app = tool.app();
  app.require_subcommand(1, 1);
  app.fallthrough();
  Flags f;
  CLI::App* explore = Subcommand(app, "explore", "Explore a world until it is seen", f);
  explore->add_option("world", f.world, "World map YAML (or MovingAI .map)")->required();
  explore->add_option("--start", f.start, "Start pose X,Y,THETA (m, rad)")->required();
  sim::RegisterExploreFlags(explore, &f.explore, &f.params);
  f.explore_sim.Register(explore, &f.explore.sim);
  tool.AddMapLimit(explore);

  CLI::App* follow = Subcommand(app, "follow", "Drive a plan with pure pursuit", f);
  follow->add_option("world", f.world, "World map YAML (or MovingAI .map)")->required();
  follow->add_option("plan", f.plan, "Plan CSV (i,x,y); - for stdin")->required();
  follow->add_option("--start", f.start, "Start pose X,Y,THETA (default: the plan's start)");
  sim::RegisterFollowFlags(follow, &f.follow);
  f.follow_sim.Register(follow, &f.follow.sim);
  tool.AddMapLimit(follow);

  CLI::App* corrupt = Subcommand(app, "corrupt", "Replace a log's reference poses by odometry", f);
  corrupt->add_option("log", f.log, "CARMEN log (plain or .gz); - for stdin")->required();
  corrupt->add_option(
      "--world", f.world,
      "World map YAML: replace every scan's ranges by ones simulated in it from "
      "the scan's reference laser pose (its own beams and range), so that a real "
      "trajectory has an exact truth in a known world (e.g. the map an-slam --poses "
      "draws from the reference)");
  f.corrupt_sim.RegisterOdometry(corrupt, &f.corrupt.noise, &f.corrupt.seed, &f.corrupt.from_zero);
  f.corrupt_sim.RegisterScanNoise(corrupt, &f.corrupt.lidar);
  tool.AddMapLimit(corrupt);
  f.corrupt_app = corrupt;

  return tool.Run(argc, argv, [&] {
    CLI::App* sub = explore->parsed() ? explore : follow->parsed() ? follow : corrupt;
    std::vector<io::NamedPath> inputs = io::MapInputPaths(f.world, "the world");
    inputs.push_back({"the plan", f.plan});
    inputs.push_back({"the log", f.log});
    tool.CheckPaths(inputs, {{"-o", f.output}, {"--truth", f.truth}});
    sim::SimFlags& flags = sub == explore  ? f.explore_sim
                           : sub == follow ? f.follow_sim
                                           : f.corrupt_sim;
    if (!flags.params_file().empty()) sim::ApplyParamFile(sub, flags.params_file());
    flags.Finish();
    if (sub == explore) return Explore(tool, f);
    return sub == follow ? Follow(tool, f) : Corrupt(tool, f);
  });
}
