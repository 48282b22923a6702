// SPDX-License-Identifier: MIT
#include "autonav/sim/follow.h"

#include <cmath>

#include "autonav/core/error.h"
#include "autonav/core/format.h"
#include "autonav/sim/world.h"

namespace autonav::sim {

std::string FollowEndName(FollowEnd end) {
  switch (end) {
    case FollowEnd::kGoal:
      return "goal";
    case FollowEnd::kCollision:
      return "collision";
    case FollowEnd::kStall:
      return "stall";
    case FollowEnd::kTimeout:
      return "timeout";
  }
  return "?";
}

core::Pose2 PlanStart(const core::Plan& plan) {
  core::Pose2 start{plan.points.at(0).x, plan.points.at(0).y, 0};
  for (size_t k = 1; k < plan.points.size(); ++k) {
    core::Vec2 d = plan.points[k] - plan.points[0];
    if (core::Norm(d) > 1e-9) {
      start.theta = std::atan2(d.y, d.x);
      break;
    }
  }
  return start;
}

namespace {

void CheckInputs(const FollowOptions& options, const core::Plan& plan) {
  options.sim.Validate();
  options.pursuit.Validate();
  if (plan.points.size() < 2) {
    throw core::InputError(options.plan_name, 0,
                           "a plan needs at least two way-points (start and goal), it has " +
                               std::to_string(plan.points.size()));
  }
  if (!(options.duration >= 0)) throw core::UsageError("--duration must be >= 0");
  if (!(options.stall_time > 0)) throw core::UsageError("--stall-time must be positive");
}

// Steps until the goal, a collision ahead, a stall or the time limit; says which and where.
void Drive(const FollowOptions& options, const World& w, core::Vec2 goal, double duration,
           PurePursuit* pursuit, Simulator* sim, FollowResult* result) {
  using core::FormatFixed;
  double best_left = core::Distance(sim->truth().position(), goal) + pursuit->length();
  double best_time = 0, next_progress = 1;
  while (true) {
    Velocity cmd = pursuit->Control(options.steer_by_odometry ? sim->odometry() : sim->truth());
    result->max_deviation = std::max(result->max_deviation, pursuit->deviation());
    if (pursuit->arrived()) {
      result->end = FollowEnd::kGoal;
      return;
    }
    const core::Vec2 here = sim->truth().position();
    const std::string to_goal = FormatFixed(core::Distance(here, goal), 3) + " m from the goal";
    if (sim->time() >= duration - 1e-9) {
      result->end = FollowEnd::kTimeout;
      result->message = "time is up after " + FormatFixed(sim->time(), 1) + " s at " +
                        PointText(here) + ", " + to_goal;
      return;
    }
    if (sim->Step(cmd.v, cmd.w).blocked) {
      result->end = FollowEnd::kCollision;
      result->message = "collision at " + PointText(here) + " after " +
                        FormatFixed(sim->time(), 2) + " s: the robot (radius " +
                        FormatFixed(options.sim.robot.radius) + " m) would touch " +
                        w.DescribeObstacle(here);
      return;
    }
    // Progress: the path still to go plus the distance to it, which shrinks as the robot moves on.
    const double left = pursuit->length() - pursuit->progress() + pursuit->deviation();
    if (left < best_left - 0.05) {
      best_left = left;
      best_time = sim->time();
    } else if (sim->time() - best_time > options.stall_time) {
      result->end = FollowEnd::kStall;
      result->message = "stalled at " + PointText(sim->truth().position()) + ": no progress for " +
                        FormatFixed(options.stall_time) + " s, " + to_goal;
      return;
    }
    if (options.progress && sim->time() >= next_progress) {
      options.progress(sim->time(), core::Distance(sim->truth().position(), goal));
      next_progress += 1;
    }
  }
}

}  // namespace

FollowResult Follow(const FollowOptions& options, const grid::Map& world, const core::Plan& plan,
                    const core::Pose2& start, io::CarmenLogWriter* log, core::Trajectory* truth) {
  CheckInputs(options, plan);
  World w(world, options.sim.robot.radius);
  w.CheckStart(start.position(), "--start");
  PurePursuit pursuit(options.pursuit, options.sim.robot.max_speed, options.sim.robot.max_turn);
  pursuit.SetPath(plan.points);
  const double duration = options.duration > 0
                              ? options.duration
                              : 60 + 4 * pursuit.length() / options.sim.robot.max_speed;
  options.sim.CheckSteps(duration, options.duration > 0 ? "--duration" : "the plan's drive time");
  if (log && !options.header.empty()) log->Comment(options.header);
  Simulator sim(options.sim, w, start, log, truth);
  sim.Start();
  FollowResult result;
  result.plan_length = pursuit.length();
  const core::Vec2 goal = plan.points.back();
  Drive(options, w, goal, duration, &pursuit, &sim, &result);
  result.time = sim.time();
  result.distance = sim.distance();
  result.goal_error = core::Distance(sim.truth().position(), goal);
  result.scans = sim.scans();
  result.odometry_messages = sim.odometry_messages();
  result.final_truth = sim.truth();
  result.final_odometry = sim.odometry();
  return result;
}

void AddFollowStats(const FollowResult& r, core::Stats* stats) {
  stats->Set("end", FollowEndName(r.end));
  if (!r.message.empty()) stats->Set("message", r.message);
  stats->Set("sim_time", r.time);
  stats->Set("distance", r.distance);
  stats->Set("plan_length", r.plan_length);
  stats->Set("max_deviation", r.max_deviation);
  stats->Set("goal_error", r.goal_error);
  stats->Set("scans", r.scans);
  stats->Set("odometry_messages", r.odometry_messages);
}

}  // namespace autonav::sim
