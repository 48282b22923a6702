// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "autonav/core/geometry.h"
#include "autonav/core/pose2.h"

namespace autonav::sim {

// A speed and turn-rate command for a differential drive.
struct Velocity {
  double v = 0;  // m/s
  double w = 0;  // rad/s
};

struct PursuitOptions {
  double lookahead = 0.4;      // metres from the robot to the point it steers at
  double tolerance = 0.1;      // metres: the goal is reached within this distance
  double turn_in_place = 0.6;  // radians: a larger heading error stops the robot to turn first
  double turn_gain = 2.0;      // turn rate per radian of heading error when turning in place
  double decel = 0.5;          // m/s^2 planned braking before a corner and the goal
  double corner = 0.5;         // radians: the path turning more than this is a corner
  void Validate() const;       // throws core::UsageError
};

// Pure pursuit (Coulter 1992) along a polyline: the robot steers on the arc through the path
// point one lookahead distance beyond its projection on the path, at the speed limit reduced so
// that the turn rate stays within its limit and the robot can brake (at `decel`) for the goal. When
// the heading error exceeds turn_in_place the robot turns on the spot instead. At a corner (the
// direction half a lookahead before a way-point and half a lookahead after it differ by more
// than `corner`) the lookahead point stops at the way-point, so the robot drives into the corner
// and turns there instead of cutting it. The projection only moves forward, so a path that
// passes near itself is followed in order.
class PurePursuit {
 public:
  PurePursuit(const PursuitOptions& options, double max_speed, double max_turn);

  // At least one point; the last is the goal.
  void SetPath(std::vector<core::Vec2> path);
  const std::vector<core::Vec2>& path() const { return path_; }
  bool empty() const { return path_.empty(); }

  // The command for the robot at `pose`; zero once the goal is within tolerance.
  Velocity Control(const core::Pose2& pose);
  bool arrived() const { return arrived_; }
  // Arc length of the robot's projection along the path, and the path's whole length.
  double progress() const { return progress_; }
  double length() const { return cumulative_.empty() ? 0 : cumulative_.back(); }
  // The robot's distance from the path at the last Control().
  double deviation() const { return deviation_; }

 private:
  void Project(core::Vec2 p);
  core::Vec2 PointAt(double s) const;
  // The arc length where the lookahead must stop: the next corner not yet reached, else the end.
  double Horizon(core::Vec2 p);

  PursuitOptions options_;
  double max_speed_;
  double max_turn_;
  std::vector<core::Vec2> path_;
  std::vector<double> cumulative_;  // arc length at each point
  std::vector<size_t> corners_;     // the way-points that are corners, in order
  size_t next_corner_ = 0;
  size_t segment_ = 0;
  double progress_ = 0;
  double deviation_ = 0;
  bool arrived_ = false;
};

}  // namespace autonav::sim
