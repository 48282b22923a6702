// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "autonav/core/laser_scan.h"
#include "autonav/core/stats.h"
#include "autonav/plan/planner.h"
#include "autonav/sim/explore_map.h"
#include "autonav/sim/pure_pursuit.h"
#include "autonav/sim/simulator.h"

namespace autonav::sim {

// What an exploration policy gets every step. The explorer localises perfectly (it is given the
// true pose, as a simulator's robot is), but it sees the world only through its scans and its
// belief map; the log it leaves holds odometry only.
struct PolicyInput {
  double t = 0;
  core::Pose2 pose;
  const core::LaserScan* scan = nullptr;  // a scan taken after the last step, else nullptr
  const std::vector<core::Vec2>* scan_points = nullptr;  // its echoes in world coordinates
  bool blocked = false;  // the last step was stopped short of a collision
  const ExploreMap* map = nullptr;
};

struct Decision {
  Velocity command;
  bool done = false;  // nothing left to explore
};

// An exploration strategy, chosen by name (--policy) with numeric parameters (--param k=v).
class ExplorePolicy {
 public:
  virtual ~ExplorePolicy() = default;
  virtual std::string name() const = 0;
  // Called once before the first Decide(), with the run's options and a seed of its own.
  virtual void Setup(const SimOptions& sim, uint64_t seed) = 0;
  virtual Decision Decide(const PolicyInput& in) = 0;
  // Policy-specific counters for --stats.
  virtual void AddStats(core::Stats* /*stats*/) const {}
  plan::ParamSet& params() { return params_; }

 protected:
  plan::ParamSet params_;
};

// random-walk or frontier; core::UsageError listing the names otherwise.
std::unique_ptr<ExplorePolicy> MakeExplorePolicy(const std::string& name);
std::vector<std::string> ExplorePolicyNames();
// One line per policy with its parameters, for --help.
std::string ExplorePolicyHelp();

std::unique_ptr<ExplorePolicy> MakeRandomWalkPolicy();
std::unique_ptr<ExplorePolicy> MakeFrontierPolicy();

}  // namespace autonav::sim
