// SPDX-License-Identifier: MIT
#include "autonav/sim/explore.h"

#include <cmath>

#include "autonav/core/error.h"
#include "autonav/sim/explore_map.h"
#include "autonav/sim/explore_policy.h"

namespace autonav::sim {
namespace {

constexpr uint64_t kPolicyStream = 3;

// The echoes of a scan (readings strictly between 0 and the maximum range) in world coordinates,
// placed from the laser's true pose: the explorer localises perfectly.
void EchoPoints(const Simulator& sim, std::vector<core::Vec2>* points) {
  points->clear();
  const core::Pose2 laser = sim.lidar().LaserPose(sim.truth());
  const core::LaserScan& scan = sim.scan();
  for (size_t k = 0; k < scan.ranges.size(); ++k) {
    const double r = scan.ranges[k];
    if (r <= 0 || r >= scan.max_range) continue;
    const double a = laser.theta + scan.BeamAngle(k);
    points->push_back({laser.x + r * std::cos(a), laser.y + r * std::sin(a)});
  }
}

// Steps the policy's commands until the coverage is reached, the policy is done or time is up.
ExploreEnd Run(const ExploreOptions& options, ExplorePolicy* policy, ExploreMap* map,
               Simulator* sim) {
  std::vector<core::Vec2> points;
  EchoPoints(*sim, &points);
  bool new_scan = true, blocked = false;
  double next_progress = 1;
  while (true) {
    if (map->coverage() >= options.coverage) return ExploreEnd::kCoverage;
    if (sim->time() >= options.duration - 1e-9) return ExploreEnd::kDuration;
    PolicyInput in{sim->time(), sim->truth(), new_scan ? &sim->scan() : nullptr,
                   &points,     blocked,      map};
    Decision d = policy->Decide(in);
    if (d.done) return ExploreEnd::kExplored;
    Simulator::Events e = sim->Step(d.command.v, d.command.w);
    map->MarkFootprint(sim->truth().position(), options.sim.robot.radius);
    new_scan = e.scan;
    blocked = e.blocked;
    if (new_scan) EchoPoints(*sim, &points);
    if (options.progress && sim->time() >= next_progress) {
      options.progress(sim->time(), map->coverage());
      next_progress += 1;
    }
  }
}

}  // namespace

std::string ExploreEndName(ExploreEnd end) {
  switch (end) {
    case ExploreEnd::kCoverage:
      return "coverage-reached";
    case ExploreEnd::kExplored:
      return "explored";
    case ExploreEnd::kDuration:
      return "duration-elapsed";
  }
  return "?";
}

ExploreResult Explore(const ExploreOptions& options, const grid::Map& world,
                      const core::Pose2& start, io::CarmenLogWriter* log, core::Trajectory* truth) {
  options.sim.Validate();
  if (!(options.coverage > 0 && options.coverage <= 1)) {
    throw core::UsageError("--coverage must be in (0, 1]");
  }
  if (!(options.duration > 0)) throw core::UsageError("--duration must be positive");
  options.sim.CheckSteps(options.duration, "--duration");
  if (!(options.belief_resolution > 0)) throw core::UsageError("--belief-resolution must be > 0");
  auto policy = MakeExplorePolicy(options.policy);
  for (const auto& [key, value] : options.params) policy->params().Set(options.policy, key, value);
  World w(world, options.sim.robot.radius);
  w.CheckStart(start.position(), "--start");
  policy->Setup(options.sim, Random::StreamSeed(options.sim.seed, kPolicyStream));

  ExploreMap map(world, start.position(), options.belief_resolution);
  if (log && !options.header.empty()) log->Comment(options.header);
  Simulator sim(options.sim, w, start, log, truth, &map);
  sim.Start();
  map.MarkFootprint(start.position(), options.sim.robot.radius);
  ExploreResult result;
  result.end = Run(options, policy.get(), &map, &sim);
  result.time = sim.time();
  result.coverage = map.coverage();
  result.reachable_cells = map.reachable_cells();
  result.reachable_area = map.reachable_area();
  result.scans = sim.scans();
  result.odometry_messages = sim.odometry_messages();
  result.distance = sim.distance();
  result.blocked_steps = sim.blocked_steps();
  result.final_truth = sim.truth();
  result.final_odometry = sim.odometry();
  policy->AddStats(&result.policy_stats);
  return result;
}

void AddExploreStats(const ExploreOptions& options, const ExploreResult& r, core::Stats* stats) {
  stats->Set("policy", options.policy);
  stats->Set("end", ExploreEndName(r.end));
  stats->Set("sim_time", r.time);
  stats->Set("coverage", r.coverage);
  stats->Set("reachable_area", r.reachable_area);
  stats->Set("reachable_cells", r.reachable_cells);
  stats->Set("scans", r.scans);
  stats->Set("odometry_messages", r.odometry_messages);
  stats->Set("distance", r.distance);
  stats->Set("blocked_steps", r.blocked_steps);
  if (!options.sim.odom_from_zero) {  // odometry and truth share a frame: its final drift
    stats->Set("odometry_error", std::hypot(r.final_truth.x - r.final_odometry.x,
                                            r.final_truth.y - r.final_odometry.y));
  }
  for (const auto& [key, value] : r.policy_stats.entries()) stats->Set(key, value);
}

}  // namespace autonav::sim
