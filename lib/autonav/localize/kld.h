// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include "autonav/core/pose2.h"
#include "autonav/core/trajectory.h"
#include "autonav/localize/sensor_model.h"

namespace autonav::localize {

// The KLD-sampling bound (Fox 2003, eq. 11): the number of samples for which, with probability
// 1 - delta (z is the standard normal quantile of 1 - delta), the Kullback-Leibler distance
// between the sample-based and the true belief over `bins` non-empty bins stays below `err`:
//   n = (k - 1) / (2 err) * (1 - 2 / (9 (k - 1)) + sqrt(2 / (9 (k - 1))) z)^3, rounded up.
// 0 when k <= 1 (one bin needs no more samples than the caller's minimum).
long long KldBound(long long bins, double err, double z);

// The histogram of particle poses that KLD-sampling and the clustering share: cells of
// `xy` x `xy` metres and `theta` radians (the heading bins wrap around).
class PoseBins {
 public:
  PoseBins(double xy, double theta);

  // A packed key of the bin holding `pose`; keys order bins by x, then y, then heading.
  uint64_t Key(const core::Pose2& pose) const;
  // The number of distinct bins the poses of `particles` fall into.
  long long CountBins(const std::vector<Particle>& particles) const;
  int theta_bins() const { return theta_bins_; }

 private:
  double inv_xy_;
  double theta_;
  int theta_bins_;
  mutable std::vector<uint64_t> keys_;
};

// The weighted mean and covariance of the particles of one cluster, the belief's best guess.
struct PoseEstimate {
  core::Pose2 mean;
  core::PoseCovariance covariance;
  double weight = 0;  // the cluster's share of the total weight
  int clusters = 0;   // how many clusters the particles form
};

// Splits the particles into clusters of bins that touch (the 26 neighbours in x, y and heading,
// amcl's rule) and returns the estimate of the heaviest cluster. The heading mean is circular,
// its variance the weighted mean squared deviation from it. Deterministic: ties go to the
// cluster with the smallest bin key.
PoseEstimate BestClusterEstimate(const std::vector<Particle>& particles, const PoseBins& bins);

// The weighted estimate over all particles (one cluster).
PoseEstimate WeightedEstimate(const std::vector<Particle>& particles);

}  // namespace autonav::localize
