// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "autonav/core/pose2.h"
#include "autonav/sim/random.h"

namespace autonav::sim {

// Wheel odometry error: the odometry motion model of Thrun, Burgard and Fox, Probabilistic
// Robotics, Table 5.6, in variance form, applied to motion substeps of at most `step_trans`
// metres and `step_rot` radians (its noise depends on the step, so the step is fixed), plus
// optional systematic errors. The defaults are those of the noisy Radish logs (`*-noisy-*.clf`).
struct OdometryNoise {
  double alpha1 = 0.05;     // rotation variance per squared rotation
  double alpha2 = 0.01;     // rotation variance per squared translation
  double alpha3 = 0.05;     // translation variance per squared translation
  double alpha4 = 0.01;     // translation variance per squared rotation
  double trans_scale = 0;   // systematic: translations read (1 + trans_scale) times too long
  double rot_scale = 0.01;  // systematic: rotations read (1 + rot_scale) times too large
  double drift = 0;         // systematic heading drift, radians per metre travelled
  double step_trans = 0.05;
  double step_rot = 0.05;

  // No random and no systematic error: odometry equals the truth.
  bool Exact() const {
    return alpha1 == 0 && alpha2 == 0 && alpha3 == 0 && alpha4 == 0 && trans_scale == 0 &&
           rot_scale == 0 && drift == 0;
  }
  void Validate() const;  // throws core::UsageError
};

// The odometry reading of one true motion `delta` (in the robot frame): the motion is split into
// rot1, trans, rot2 (a backward motion as a reversed forward one), each part is perturbed by
// zero-mean Gaussian noise and scaled, and the reading is returned as a motion in the form of
// `delta`. The variances are the model's for the arc through both poses (rot1 = rot2 = half the
// turn), what a differential drive does, so that sideways wobble in a reference trajectory is
// not taken for quarter turns. With all noise zero the reading is `delta` (to rounding).
core::Pose2 SampleOdometry(const core::Pose2& delta, const OdometryNoise& noise, Random& rng);

// Dead reckoning along a true trajectory given pose by pose (the simulator's steps): whenever
// the true motion since the last substep reaches a step bound, that motion is sampled into the
// odometry. Pose() adds the motion not yet sampled without noise, so output times do not change
// the noise and exact noise gives odometry == truth.
class OdometryTracker {
 public:
  OdometryTracker(const OdometryNoise& noise, const core::Pose2& truth, const core::Pose2& odometry,
                  Random* rng);
  void Update(const core::Pose2& truth);
  core::Pose2 Pose(const core::Pose2& truth) const;

 private:
  OdometryNoise noise_;
  Random* rng_;
  core::Pose2 last_truth_;
  core::Pose2 odometry_;
};

// Dead reckoning between two poses of a reference trajectory: the straight-line interpolation
// from `from` to `to` is cut into the fewest equal substeps within the step bounds, each sampled;
// returns the odometry pose reached from `odometry`. The sampled readings are appended to
// `readings` when given (composing them onto `odometry` gives the result).
core::Pose2 DeadReckon(const core::Pose2& from, const core::Pose2& to, const core::Pose2& odometry,
                       const OdometryNoise& noise, Random& rng,
                       std::vector<core::Pose2>* readings = nullptr);

}  // namespace autonav::sim
