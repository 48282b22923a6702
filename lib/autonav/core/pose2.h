// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>
#include <numbers>

#include "autonav/core/geometry.h"

namespace autonav::core {

// An angle wrapped into [-pi, pi).
inline double NormalizeAngle(double a) {
  constexpr double kTwoPi = 2 * std::numbers::pi;
  if (a >= -std::numbers::pi && a < std::numbers::pi) return a;
  a = std::fmod(a + std::numbers::pi, kTwoPi);
  if (a < 0) a += kTwoPi;
  return a - std::numbers::pi;
}

// A rigid 2D pose: position in metres and heading in radians (x right, y up, counter-clockwise).
// As a transform it maps a point p of its own frame to R(theta) p + (x, y).
struct Pose2 {
  double x = 0;
  double y = 0;
  double theta = 0;

  Vec2 position() const { return {x, y}; }
  // The point of this pose's frame at `local`, in the parent frame.
  Vec2 Apply(Vec2 local) const {
    double c = std::cos(theta), s = std::sin(theta);
    return {x + c * local.x - s * local.y, y + s * local.x + c * local.y};
  }
  friend bool operator==(const Pose2& a, const Pose2& b) = default;
};

// a ∘ b: the pose b, given in a's frame, expressed in a's parent frame.
inline Pose2 Compose(const Pose2& a, const Pose2& b) {
  Vec2 p = a.Apply({b.x, b.y});
  return {p.x, p.y, NormalizeAngle(a.theta + b.theta)};
}

// The inverse transform: Compose(a, Inverse(a)) is the identity.
inline Pose2 Inverse(const Pose2& a) {
  double c = std::cos(a.theta), s = std::sin(a.theta);
  return {-c * a.x - s * a.y, s * a.x - c * a.y, NormalizeAngle(-a.theta)};
}

// The motion from a to b in a's frame: Compose(a, Between(a, b)) == b.
inline Pose2 Between(const Pose2& a, const Pose2& b) {
  double c = std::cos(a.theta), s = std::sin(a.theta);
  double dx = b.x - a.x, dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, NormalizeAngle(b.theta - a.theta)};
}

}  // namespace autonav::core
