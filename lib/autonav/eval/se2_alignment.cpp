// SPDX-License-Identifier: MIT
#include "autonav/eval/se2_alignment.h"

#include <cmath>
#include <stdexcept>

namespace autonav::eval {
namespace {

core::Vec2 Centroid(const std::vector<core::Vec2>& points) {
  core::Vec2 sum;
  for (const core::Vec2& p : points) sum = sum + p;
  return (1.0 / static_cast<double>(points.size())) * sum;
}

}  // namespace

core::Pose2 AlignSe2(const std::vector<core::Vec2>& from, const std::vector<core::Vec2>& to) {
  if (from.empty() || from.size() != to.size()) {
    throw std::invalid_argument("AlignSe2: the point lists must be equally long and not empty");
  }
  const core::Vec2 cf = Centroid(from), ct = Centroid(to);
  // The 2D cross-covariance reduces to two sums: the cosine and sine parts of the rotation.
  double dot = 0, cross = 0;
  for (size_t k = 0; k < from.size(); ++k) {
    const core::Vec2 a = from[k] - cf, b = to[k] - ct;
    dot += a.x * b.x + a.y * b.y;
    cross += a.x * b.y - a.y * b.x;
  }
  const double theta =
      (dot == 0 && cross == 0) ? 0.0 : core::NormalizeAngle(std::atan2(cross, dot));
  const double c = std::cos(theta), s = std::sin(theta);
  // t = ct - R cf, so that the centroid of `from` lands on the centroid of `to`.
  return {ct.x - (c * cf.x - s * cf.y), ct.y - (s * cf.x + c * cf.y), theta};
}

}  // namespace autonav::eval
