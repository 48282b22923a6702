// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string_view>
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

// What a localizer knew when it gave a pose: whether it trusts it, and how many places it
// still considers.
struct PoseBelief {
  enum class Status {
    kConverged,  // one hypothesis holds nearly all the weight, and its scans fit the map
    kAmbiguous,  // several places remain possible (or one has not held long enough)
    kLost,       // the best hypothesis' scans do not fit the map
  };
  Status status = Status::kAmbiguous;
  int hypotheses = 0;      // particle clusters that hold at least 1% of the weight
  double best_weight = 0;  // the share of the weight of the best one
};

// "converged", "ambiguous", "lost".
std::string_view StatusName(PoseBelief::Status status);
// The status named `name`, or nullopt.
std::optional<PoseBelief::Status> ParseStatus(std::string_view name);

// A trajectory in time order; `covariances` and `beliefs` are empty or hold one entry per pose.
struct Trajectory {
  std::vector<TimedPose> poses;
  std::vector<PoseCovariance> covariances;
  std::vector<PoseBelief> beliefs;
};

}  // namespace autonav::core
