// SPDX-License-Identifier: MIT
#pragma once

#include "autonav/core/pose2.h"
#include "autonav/localize/localize_options.h"
#include "autonav/sim/random.h"

namespace autonav::localize {

// One odometry motion split into rotate, translate, rotate, with the standard deviation of the
// noise of each part (see MotionOptions).
struct MotionStep {
  double rot1 = 0, trans = 0, rot2 = 0;
  double sd_rot1 = 0, sd_trans = 0, sd_rot2 = 0;
};

// The differential-drive odometry motion model (Probabilistic Robotics, Table 5.6). A motion
// shorter than 1 cm has no rot1 (all its turn is rot2), as in amcl. A backward motion is scored
// by its deviation from the reversed heading, so driving backwards is not taken for a half turn.
class MotionModel {
 public:
  explicit MotionModel(const MotionOptions& options) : options_(options) {}

  // The parts and noise of the odometry motion `delta` (in the robot frame, Between(a, b)).
  MotionStep Decompose(const core::Pose2& delta) const;
  // `pose` moved by one noisy sample of `step`.
  static core::Pose2 Sample(const core::Pose2& pose, const MotionStep& step, sim::Random& rng);

 private:
  MotionOptions options_;
};

}  // namespace autonav::localize
