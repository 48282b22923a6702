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
  double weight = 0;   // the cluster's share of the total weight
  int clusters = 0;    // how many clusters the particles form
  int hypotheses = 0;  // how many of them hold at least kSignificantWeight of the weight
};

constexpr double kSignificantWeight = 0.01;

// The particles split into clusters of bins that touch (the 26 neighbours in x, y and heading,
// amcl's rule). Deterministic: clusters are numbered in the order of their smallest bin key,
// and ties for the heaviest go to the lower number.
struct Clusters {
  std::vector<int> of;         // per particle: its cluster, 0 .. count() - 1
  std::vector<double> weight;  // per cluster: the sum of its particles' weights
  int best = -1;               // the heaviest cluster (-1: no particle)
  int count() const { return static_cast<int>(weight.size()); }
};
Clusters ClusterParticles(const std::vector<Particle>& particles, const PoseBins& bins);

// The estimate of one cluster: the weighted mean and covariance of its particles, the heading
// mean circular and its variance the weighted mean squared deviation from it.
PoseEstimate ClusterEstimate(const std::vector<Particle>& particles, const Clusters& clusters,
                             int cluster);

// The estimate of the heaviest cluster.
PoseEstimate BestClusterEstimate(const std::vector<Particle>& particles, const PoseBins& bins);

// The weighted estimate over all particles (one cluster).
PoseEstimate WeightedEstimate(const std::vector<Particle>& particles);

}  // namespace autonav::localize
