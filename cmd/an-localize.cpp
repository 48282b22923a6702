// SPDX-License-Identifier: MIT
// an-localize: Monte Carlo localization (amcl's KLD-sampling particle filter) on a known map.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iostream>

#include "autonav/app/checks.h"
#include "autonav/app/tool.h"
#include "autonav/core/format.h"
#include "autonav/io/carmen_log.h"
#include "autonav/io/files.h"
#include "autonav/io/map_io.h"
#include "autonav/io/particles_csv.h"
#include "autonav/io/trajectory_csv.h"
#include "autonav/localize/localizer.h"

using autonav::core::ExitCode;
using autonav::core::FormatFixed;
namespace io = autonav::io;
namespace loc = autonav::localize;

namespace {

// Which scans' clouds go to --particles-out: the first scan at or after each --particles-at
// time, and every --particles-every-th scan.
class CloudChoice {
 public:
  CloudChoice(std::vector<double> times, long long every)
      : times_(std::move(times)), every_(every) {
    std::sort(times_.begin(), times_.end());
  }
  bool operator()(long long index, double t) {
    bool want = every_ > 0 && index % every_ == 0;
    for (; next_ < times_.size() && times_[next_] <= t; ++next_) want = true;
    return want;
  }

 private:
  std::vector<double> times_;
  long long every_;
  size_t next_ = 0;
};

io::ParticleCloud ToCloud(double t, const std::vector<loc::Particle>& particles) {
  io::ParticleCloud c{t, {}, {}};
  for (const loc::Particle& p : particles) {
    c.poses.push_back(p.pose);
    c.weights.push_back(p.weight);
  }
  return c;
}

// The closing line: whether to trust the last pose.
std::string Verdict(const loc::LocalizeResult& r, const autonav::core::TimedPose& last,
                    const autonav::core::PoseBelief& b) {
  using Status = autonav::core::PoseBelief::Status;
  const std::string pose =
      FormatFixed(last.x, 3) + "," + FormatFixed(last.y, 3) + "," + FormatFixed(last.theta, 3);
  const std::string weight = FormatFixed(100 * b.best_weight, 1) + "% of the weight";
  switch (b.status) {
    case Status::kConverged:
      return "converged: " + pose + " (since scan " + std::to_string(r.converged_from) +
             " of those used; the best hypothesis holds " + weight + ")";
    case Status::kAmbiguous: {
      std::string why;
      if (r.last_alias && r.last_alias->alias) {
        const autonav::core::Pose2& a = *r.last_alias->alias;
        why = "; the recent scans fit " + FormatFixed(a.x, 2) + "," + FormatFixed(a.y, 2) +
              " about as well (" + FormatFixed(100 * r.last_alias->alias_fit, 0) + "% vs " +
              FormatFixed(100 * r.last_alias->estimate_fit, 0) + "%)";
      }
      return "ambiguous: " + std::to_string(b.hypotheses) + " hypotheses, the best (" + pose +
             ") holds " + weight + why + "; do not act on this pose yet";
    }
    case Status::kLost:
      return "lost: the scans do not fit the map at the best hypothesis (" + pose +
             "); do not act on this pose";
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  autonav::app::Tool tool(
      "an-localize",
      "Track a robot on a known map from a CARMEN log of laser scans with odometry poses: Monte\n"
      "Carlo localization with KLD-sampling (amcl's algorithm). Writes one row per scan,\n"
      "t,x,y,theta,cov_xx,cov_xy,cov_yy,cov_tt: the weighted mean and covariance of the heaviest\n"
      "particle cluster in the map frame. Start from --initial X,Y,THETA[,SX,SY,ST] or --global.\n"
      "Deterministic for a given --seed. See docs/localize.md.",
      "  an-localize map.yaml run.clf --initial 1,1,0 -o poses.csv\n"
      "  an-localize map.yaml run.clf.gz --global -o poses.csv\n"
      "  an-localize intel.yaml intel-noisy-s1.clf.gz --initial 0.6,-0.03,-0.35 -o poses.csv \\\n"
      "      --stats run.json\n"
      "  an-localize map.yaml run.clf --initial 1,1,0 -o poses.csv --particles-out cloud.csv \\\n"
      "      --particles-at 0,10,20 && an-render map.yaml --particles cloud.csv -o cloud.png\n"
      "  an-eval traj poses.csv truth.csv --align none\n");
  auto& app = tool.app();
  std::string map_path, log_path, output, particles_path;
  std::vector<double> particles_at;
  long long particles_every = 0;
  loc::LocalizeOptions options;
  loc::LocalizeFlags flags;
  app.add_option("map", map_path, "Map YAML (or MovingAI .map)")->required();
  app.add_option("log", log_path, "CARMEN log (plain or .gz); - for stdin")->required();
  app.add_option("-o,--output", output, "Pose CSV to write; - for stdout")->required();
  app.add_option("--particles-out", particles_path,
                 "Particle CSV (t,x,y,theta,weight) of chosen scans (default: the first and the "
                 "last cloud)");
  app.add_option("--particles-at", particles_at, "Times T1,T2,...: the first scan at or after each")
      ->delimiter(',');
  app.add_option("--particles-every", particles_every, "Every N-th scan's cloud")
      ->check(autonav::app::AtLeast(0));
  flags.Register(&app, &options);
  tool.AddMapLimit();

  return tool.Run(argc, argv, [&] {
    std::vector<io::NamedPath> inputs = io::MapInputPaths(map_path, "the map");
    inputs.push_back({"the log", log_path});
    tool.CheckPaths(inputs, {{"-o", output}, {"--particles-out", particles_path}});
    flags.Finish();
    autonav::grid::Map map = io::ReadMap(map_path, tool.max_cells());
    io::CarmenLogInput in(log_path);
    io::CarmenLogReader reader(in.stream(), in.name());
    const bool default_clouds = particles_at.empty() && particles_every <= 0;
    CloudChoice choice(particles_at, default_clouds ? 0 : particles_every);
    std::optional<io::OutputFile> clouds;
    loc::LocalizeHooks hooks;
    if (!particles_path.empty()) {
      clouds.emplace(particles_path);
      io::WriteParticlesHeader(clouds->stream());
      hooks.want_cloud = [&](long long i, double t) {
        return (default_clouds && i == 0) || choice(i, t);
      };
      hooks.cloud = [&](double t, const std::vector<loc::Particle>& p) {
        io::WriteParticleCloud(clouds->stream(), ToCloud(t, p));
      };
    }
    const bool progress = !tool.quiet() && isatty(STDERR_FILENO);
    if (progress) {
      hooks.progress = [](long long i, const loc::ScanResult& r) {
        if (i % 10 == 0) {
          std::cerr << "\ran-localize: scan " << i << ", " << r.particles << " particles\033[K"
                    << std::flush;
        }
      };
    }
    const auto clock = std::chrono::steady_clock::now();
    loc::LocalizeResult r = loc::Localize(options, map, map_path, reader, hooks);
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - clock;
    if (progress) std::cerr << "\r\033[K" << std::flush;
    if (const std::string warning =
            io::LogEndWarning(in.name(), in.truncated(), reader.line(), reader.truncated_line());
        !warning.empty())
      tool.Warn(warning);

    io::OutputFile out(output);
    io::WriteTrajectory(out.stream(), r.trajectory);
    if (clouds) {
      const double t_end = r.trajectory.poses.back().t;
      if (default_clouds && r.scans > 1)
        io::WriteParticleCloud(clouds->stream(), ToCloud(t_end, r.final_particles));
      clouds->Commit();
    }
    out.Commit();

    autonav::core::Stats stats;
    stats.Set("scans", r.scans);
    stats.Set("skipped_scans", r.skipped_scans);
    stats.Set("updates", r.updates);
    stats.Set("resamples", r.resamples);
    stats.Set("injected", r.injected);
    stats.Set("mean_particles", r.MeanParticles());
    stats.Set("first_fit", r.first_fit);
    const autonav::core::PoseBelief& belief = r.trajectory.beliefs.back();
    stats.Set("status", std::string(autonav::core::StatusName(belief.status)));
    stats.Set("hypotheses", belief.hypotheses);
    stats.Set("best_weight", belief.best_weight);
    stats.Set("converged_from", r.converged_from);
    stats.Set("lost_scans", r.lost_scans);
    stats.Set("alias_searches", r.alias_searches);
    stats.Set("aliases", r.aliases);
    if (r.last_alias) {
      stats.Set("last_alias_estimate_fit", r.last_alias->estimate_fit);
      stats.Set("last_alias_fit", r.last_alias->alias_fit);
      if (r.last_alias->alias) {
        stats.Set("last_alias_x", r.last_alias->alias->x);
        stats.Set("last_alias_y", r.last_alias->alias->y);
      }
    }
    stats.Set("wall_s", wall.count());
    stats.Set("loop_s", r.loop_seconds);
    stats.Set("updates_per_s", r.loop_seconds > 0 ? r.updates / r.loop_seconds : 0.0);
    stats.Set("scans_per_s", r.loop_seconds > 0 ? r.scans / r.loop_seconds : 0.0);
    tool.WriteStats(stats);
    const autonav::core::TimedPose& last = r.trajectory.poses.back();
    tool.Info(std::to_string(r.scans) + " scans, " + std::to_string(r.updates) + " updates, " +
              FormatFixed(r.MeanParticles(), 0) + " particles on average -> " + output);
    tool.Info(Verdict(r, last, belief));
    return ExitCode::kSuccess;
  });
}
