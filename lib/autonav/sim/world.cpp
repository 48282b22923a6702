// SPDX-License-Identifier: MIT
#include "autonav/sim/world.h"

#include <cmath>

#include "autonav/core/error.h"
#include "autonav/core/format.h"

namespace autonav::sim {
namespace {

// The clearance tests check the chord of each step; an arc of one step bulges from its chord by
// far less than this, which is added to the radius to cover it.
constexpr double kArcSlack = 1e-6;

}  // namespace

void RobotOptions::Validate() const {
  if (!(radius > 0)) throw core::UsageError("--radius must be positive");
  if (!(max_speed > 0)) throw core::UsageError("--max-speed must be positive");
  if (!(max_turn > 0)) throw core::UsageError("--max-turn must be positive");
  if (!(max_accel > 0)) throw core::UsageError("--max-accel must be positive");
  if (!(max_turn_accel > 0)) throw core::UsageError("--max-turn-accel must be positive");
}

core::Pose2 Drive(const core::Pose2& p, double v, double w, double dt) {
  const double dtheta = w * dt;
  if (std::abs(dtheta) < 1e-9) {
    const double h = p.theta + dtheta / 2;
    return {p.x + v * dt * std::cos(h), p.y + v * dt * std::sin(h),
            core::NormalizeAngle(p.theta + dtheta)};
  }
  const double r = v / w, th = p.theta + dtheta;
  return {p.x + r * (std::sin(th) - std::sin(p.theta)),
          p.y - r * (std::cos(th) - std::cos(p.theta)), core::NormalizeAngle(th)};
}

World::World(const grid::Map& map, double robot_radius)
    : map_(map),
      radius_(robot_radius),
      caster_(map, true),
      clearance_(map, true, robot_radius + 2 * map.resolution()) {}

bool World::PoseClear(core::Vec2 p) const {
  return map_.Bounds().Contains(p) && clearance_.PointClear(p, radius_ + kArcSlack);
}

bool World::MoveClear(core::Vec2 a, core::Vec2 b) const {
  return map_.Bounds().Contains(b) && clearance_.SegmentClear(a, b, radius_ + kArcSlack);
}

std::string World::DescribeObstacle(core::Vec2 p) const {
  return clearance_.DescribeNearestBlocked(p, radius_);
}

void World::CheckStart(core::Vec2 p, const std::string& what) const {
  if (!map_.Bounds().Contains(p)) {
    throw core::UsageError(what + " " + PointText(p) + " lies outside the map");
  }
  if (!PoseClear(p)) {
    throw core::UsageError(what + " " + PointText(p) + ": the robot (radius " +
                           core::FormatFixed(radius_) + " m) overlaps " + DescribeObstacle(p));
  }
}

std::string PointText(core::Vec2 p) {
  return "(" + core::FormatFixed(p.x, 3) + ", " + core::FormatFixed(p.y, 3) + ")";
}

}  // namespace autonav::sim
