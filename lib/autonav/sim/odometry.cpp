// SPDX-License-Identifier: MIT
#include "autonav/sim/odometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "autonav/core/error.h"
#include "autonav/core/saturate.h"

namespace autonav::sim {
namespace {

bool ReachesStep(const core::Pose2& d, const OdometryNoise& n) {
  return std::hypot(d.x, d.y) >= n.step_trans || std::abs(d.theta) >= n.step_rot;
}

}  // namespace

void OdometryNoise::Validate() const {
  if (!(alpha1 >= 0 && alpha2 >= 0 && alpha3 >= 0 && alpha4 >= 0)) {
    throw core::UsageError("--odom-alpha: every alpha must be >= 0");
  }
  if (!(trans_scale > -1 && rot_scale > -1)) {
    throw core::UsageError("--odom-scale: scale errors must be > -1");
  }
  if (!(step_trans > 0 && step_rot > 0)) {
    throw core::UsageError("--odom-step: substep bounds must be positive");
  }
}

core::Pose2 SampleOdometry(const core::Pose2& delta, const OdometryNoise& n, Random& rng) {
  double trans = std::hypot(delta.x, delta.y);
  double rot1 = std::atan2(delta.y, delta.x);
  if (std::abs(rot1) > std::numbers::pi / 2) {  // driving backwards
    rot1 = core::NormalizeAngle(rot1 - std::numbers::pi);
    trans = -trans;
  }
  double rot2 = core::NormalizeAngle(delta.theta - rot1);
  // The variances are those of the arc through both poses (rot1 = rot2 = half the turn), the
  // motion a differential drive makes: the few millimetres a SLAM reference wobbles sideways
  // would otherwise count as quarter turns and get their noise.
  const double half = delta.theta / 2;
  const double r1 = half * half, r2 = half * half;
  const double tt = trans * trans;
  double h_rot1 = rot1 - rng.Normal(std::sqrt(n.alpha1 * r1 + n.alpha2 * tt));
  double h_trans = trans - rng.Normal(std::sqrt(n.alpha3 * tt + n.alpha4 * (r1 + r2)));
  double h_rot2 = rot2 - rng.Normal(std::sqrt(n.alpha1 * r2 + n.alpha2 * tt));
  h_trans *= 1 + n.trans_scale;
  h_rot1 *= 1 + n.rot_scale;
  h_rot2 = h_rot2 * (1 + n.rot_scale) + n.drift * std::abs(trans);
  return {h_trans * std::cos(h_rot1), h_trans * std::sin(h_rot1),
          core::NormalizeAngle(h_rot1 + h_rot2)};
}

OdometryTracker::OdometryTracker(const OdometryNoise& noise, const core::Pose2& truth,
                                 const core::Pose2& odometry, Random* rng)
    : noise_(noise), rng_(rng), last_truth_(truth), odometry_(odometry) {}

void OdometryTracker::Update(const core::Pose2& truth) {
  core::Pose2 delta = core::Between(last_truth_, truth);
  if (!ReachesStep(delta, noise_)) return;
  odometry_ = core::Compose(odometry_, SampleOdometry(delta, noise_, *rng_));
  last_truth_ = truth;
}

core::Pose2 OdometryTracker::Pose(const core::Pose2& truth) const {
  return core::Compose(odometry_, core::Between(last_truth_, truth));
}

core::Pose2 DeadReckon(const core::Pose2& from, const core::Pose2& to, const core::Pose2& odometry,
                       const OdometryNoise& noise, Random& rng,
                       std::vector<core::Pose2>* readings) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double dtheta = core::NormalizeAngle(to.theta - from.theta);
  const double steps =
      std::max(std::hypot(dx, dy) / noise.step_trans, std::abs(dtheta) / noise.step_rot);
  const int n = std::max(1, core::CeilToInt(steps - 1e-9));
  core::Pose2 odom = odometry, prev = from;
  for (int k = 1; k <= n; ++k) {
    double s = static_cast<double>(k) / n;
    core::Pose2 next = k == n ? to
                              : core::Pose2{from.x + s * dx, from.y + s * dy,
                                            core::NormalizeAngle(from.theta + s * dtheta)};
    core::Pose2 reading = SampleOdometry(core::Between(prev, next), noise, rng);
    if (readings) readings->push_back(reading);
    odom = core::Compose(odom, reading);
    prev = next;
  }
  return odom;
}

}  // namespace autonav::sim
