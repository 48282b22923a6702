// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <vector>

namespace autonav::core {

// A robot pose at time t (seconds): position in metres, heading in radians (x right, y up).
struct TimedPose {
  double t = 0;
  double x = 0;
  double y = 0;
  double theta = 0;
};

// The covariance of a pose estimate: xx, xy, yy in square metres, tt in square radians.
struct PoseCovariance {
  double xx = 0;
  double xy = 0;
  double yy = 0;
  double tt = 0;
};

// A trajectory in time order; `covariances` is empty or holds one entry per pose.
struct Trajectory {
  std::vector<TimedPose> poses;
  std::vector<PoseCovariance> covariances;
};

}  // namespace autonav::core
