// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "autonav/core/pose2.h"
#include "autonav/grid/map.h"
#include "autonav/plan/clearance.h"
#include "autonav/sim/ray_caster.h"

namespace autonav::sim {

// The robot's body and motion limits; a Pioneer-class differential drive by default.
struct RobotOptions {
  double radius = 0.2;          // metres, the robot is a disc
  double max_speed = 0.5;       // m/s
  double max_turn = 1.0;        // rad/s
  double max_accel = 1.0;       // m/s^2
  double max_turn_accel = 3.0;  // rad/s^2
  void Validate() const;        // throws core::UsageError
};

// Exact motion of a differential drive at speed v and turn rate w for dt seconds (an arc).
core::Pose2 Drive(const core::Pose2& pose, double v, double w, double dt);

// The true world of a simulation: the occupancy grid (occupied and unknown cells are solid),
// its ray caster for the lidar, and the exact clearance tests that keep the robot's disc out of
// every solid cell. The map must outlive the world.
class World {
 public:
  World(const grid::Map& map, double robot_radius);
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const grid::Map& map() const { return map_; }
  const RayCaster& caster() const { return caster_; }
  double radius() const { return radius_; }
  // Whether the robot's disc at p lies in the map and clear of solid cells.
  bool PoseClear(core::Vec2 p) const;
  // Whether the disc swept from a to b stays clear.
  bool MoveClear(core::Vec2 a, core::Vec2 b) const;
  // "the occupied cell at (x, y)" nearest to p, for messages.
  std::string DescribeObstacle(core::Vec2 p) const;
  // Throws core::UsageError("<what> (x, y): ...") unless the robot may stand at p.
  void CheckStart(core::Vec2 p, const std::string& what) const;

 private:
  const grid::Map& map_;
  double radius_;
  RayCaster caster_;
  plan::Clearance clearance_;
};

// "(x, y)" with millimetres, for messages.
std::string PointText(core::Vec2 p);

}  // namespace autonav::sim
