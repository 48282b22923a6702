// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <string>

#include "autonav/core/obstacles.h"
#include "autonav/core/pose2.h"
#include "autonav/core/stats.h"
#include "autonav/core/trajectory.h"
#include "autonav/grid/map.h"
#include "autonav/io/carmen_log.h"
#include "autonav/sim/pure_pursuit.h"
#include "autonav/sim/simulator.h"

namespace autonav::sim {

// One drive along a plan (an-sim follow).
struct FollowOptions {
  PursuitOptions pursuit;
  double duration = 0;             // simulated seconds at most; 0: 60 + 4 x the plan's driving time
  double stall_time = 10;          // seconds without getting 5 cm closer to the goal is a stall
  bool steer_by_odometry = false;  // steer by the odometry pose instead of the true pose
  std::string plan_name = "plan";  // for messages
  std::string header;              // a comment for the log's first line
  SimOptions sim;
  std::function<void(double t, double left)> progress;  // about once per simulated second
};

enum class FollowEnd { kGoal, kCollision, kStall, kTimeout };
std::string FollowEndName(FollowEnd end);  // goal, collision, stall, timeout

struct FollowResult {
  FollowEnd end = FollowEnd::kTimeout;
  std::string message;  // where and why it stopped, for anything but kGoal
  double time = 0;
  double distance = 0;  // metres driven
  double plan_length = 0;
  double max_deviation = 0;  // metres between the robot and the plan, at most
  double goal_error = 0;     // metres from the final true position to the goal
  long long scans = 0;
  long long odometry_messages = 0;
  core::Pose2 final_truth;
  core::Pose2 final_odometry;
};

// Drives `plan` from `start` with pure pursuit in `world`. The robot stops at the goal, when its
// disc would touch a solid cell (a collision: it stops short of it), when it stalls or when the
// time is up; the log and truth hold the drive up to there. Throws core::InputError for a plan
// of fewer than two way-points and core::UsageError for a bad start or option.
FollowResult Follow(const FollowOptions& options, const grid::Map& world, const core::Plan& plan,
                    const core::Pose2& start, io::CarmenLogWriter* log, core::Trajectory* truth);

// The default start of a plan: its first way-point, heading for the next distinct one.
core::Pose2 PlanStart(const core::Plan& plan);

void AddFollowStats(const FollowResult& result, core::Stats* stats);

}  // namespace autonav::sim
