// SPDX-License-Identifier: MIT
#include "autonav/localize/motion_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace autonav::localize {
namespace {

// The smaller deviation of `rot` from straight ahead and from straight back.
double RotationForNoise(double rot) {
  return std::min(std::abs(core::NormalizeAngle(rot)),
                  std::abs(core::NormalizeAngle(rot - std::numbers::pi)));
}

}  // namespace

MotionStep MotionModel::Decompose(const core::Pose2& delta) const {
  MotionStep s;
  s.trans = std::hypot(delta.x, delta.y);
  s.rot1 = s.trans < 0.01 ? 0.0 : std::atan2(delta.y, delta.x);
  s.rot2 = core::NormalizeAngle(delta.theta - s.rot1);
  const double r1 = RotationForNoise(s.rot1), r2 = RotationForNoise(s.rot2);
  const double t2 = s.trans * s.trans;
  const MotionOptions& a = options_;
  s.sd_rot1 = std::sqrt(a.alpha1 * r1 * r1 + a.alpha2 * t2);
  s.sd_trans = std::sqrt(a.alpha3 * t2 + a.alpha4 * (r1 * r1 + r2 * r2));
  s.sd_rot2 = std::sqrt(a.alpha1 * r2 * r2 + a.alpha2 * t2);
  return s;
}

core::Pose2 MotionModel::Sample(const core::Pose2& pose, const MotionStep& s, sim::Random& rng) {
  const double rot1 = s.rot1 - rng.Normal(s.sd_rot1);
  const double trans = s.trans - rng.Normal(s.sd_trans);
  const double rot2 = s.rot2 - rng.Normal(s.sd_rot2);
  const double heading = pose.theta + rot1;
  return {pose.x + trans * std::cos(heading), pose.y + trans * std::sin(heading),
          core::NormalizeAngle(heading + rot2)};
}

}  // namespace autonav::localize
