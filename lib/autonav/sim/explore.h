// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "autonav/core/pose2.h"
#include "autonav/core/stats.h"
#include "autonav/core/trajectory.h"
#include "autonav/grid/map.h"
#include "autonav/io/carmen_log.h"
#include "autonav/sim/simulator.h"

namespace autonav::sim {

// One exploration run (an-sim explore).
struct ExploreOptions {
  std::string policy = "frontier";
  std::vector<std::pair<std::string, std::string>> params;  // --param key=value, in order
  double coverage = 0.99;           // stop once this share of the reachable free space is seen
  double duration = 1800;           // simulated seconds at most
  double belief_resolution = 0.05;  // metres per block of the robot's belief map
  std::string header;               // a comment for the log's first line (provenance)
  SimOptions sim;
  // Called about once per simulated second (for a progress line on a terminal).
  std::function<void(double t, double coverage)> progress;
};

enum class ExploreEnd { kCoverage, kExplored, kDuration };
// coverage-reached, explored (no reachable frontier left), duration-elapsed
std::string ExploreEndName(ExploreEnd end);

struct ExploreResult {
  ExploreEnd end = ExploreEnd::kDuration;
  double time = 0;      // simulated seconds
  double coverage = 0;  // share of the reachable free space seen
  long long reachable_cells = 0;
  double reachable_area = 0;  // square metres
  long long scans = 0;
  long long odometry_messages = 0;
  double distance = 0;          // metres driven
  long long blocked_steps = 0;  // steps the emergency stop cut short
  core::Pose2 final_truth;
  core::Pose2 final_odometry;
  core::Stats policy_stats;
};

// Explores `world` from `start` with the named policy until the coverage is reached, nothing is
// left to explore or the duration runs out, writing the log (odometry only) to `log` and the
// true pose at every scan to `truth`. Throws core::UsageError for a bad start, policy or option.
ExploreResult Explore(const ExploreOptions& options, const grid::Map& world,
                      const core::Pose2& start, io::CarmenLogWriter* log, core::Trajectory* truth);

// --stats entries of a run: end, sim_time, coverage, reachable_area, scans, distance, ...
void AddExploreStats(const ExploreOptions& options, const ExploreResult& result,
                     core::Stats* stats);

}  // namespace autonav::sim
