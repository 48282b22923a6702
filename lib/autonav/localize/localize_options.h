// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <numbers>
#include <optional>
#include <string>

#include "autonav/core/pose2.h"

namespace autonav::localize {

// The odometry motion model of a differential drive (Thrun, Burgard and Fox, Probabilistic
// Robotics, Table 5.6, as amcl's "diff" model): the motion between two odometry poses is split
// into rot1, trans, rot2, and each part gets zero-mean Gaussian noise with the variances
//   rot1, rot2: alpha1 * rot^2 + alpha2 * trans^2,   trans: alpha3 * trans^2 + alpha4 * (rot1^2 +
//   rot2^2).
// The defaults are plain wheel odometry on an indoor floor, as standard deviations per update:
// 10% of a rotation, 0.045 rad (2.6 degrees) per metre driven, 7% of a translation and 4.5 cm per
// radian turned (docs/localize.md: the results change little at half or twice these).
struct MotionOptions {
  double alpha1 = 0.01;   // rotation variance per squared rotation
  double alpha2 = 0.002;  // rotation variance per squared translation
  double alpha3 = 0.005;  // translation variance per squared translation
  double alpha4 = 0.002;  // translation variance per squared rotation
};

// The laser's measurement model. "likelihood-field": each beam end point is scored by its
// distance d to the nearest occupied cell, p = z_hit * exp(-d^2 / (2 sigma_hit^2)) + z_rand /
// range_max, with d capped at max_dist; no-echo readings are skipped. "beam": the expected range
// is ray-cast, p = z_hit * N(z; z*, sigma_hit) + z_short * lambda e^(-lambda z) (z < z*) +
// z_max [z >= range_max] + z_rand / range_max. Beams are subsampled to at most `beams` (the
// default is every beam of a 1-degree 180-degree scanner; the tempering of ParticleFilter keeps
// so many from collapsing the filter). sigma_hit 0 means HitSigma(): the range noise and the
// map's cell size together.
struct SensorOptions {
  std::string model = "likelihood-field";
  int beams = 180;
  double z_hit = 0.95;
  double z_short = 0.1;
  double z_max = 0.05;
  double z_rand = 0.05;
  double sigma_hit = 0;       // metres; 0: HitSigma(resolution)
  double range_noise = 0.01;  // metres, the laser's range standard deviation (for HitSigma)
  double lambda_short = 0.1;  // 1/metres
  double max_dist = 2.0;      // metres, the cap of the distance field
  double range_min = 0.0;     // readings at or below this are invalid, metres
  double range_max = 0.0;     // 0: the scan's own maximum range; readings at or beyond: no echo

  // The hit standard deviation on a map of cells `resolution` metres wide: sigma_hit if set,
  // else sqrt(range_noise^2 + resolution^2). A wall is known only to its cell and the field
  // measures between cell centres, so an end point on a wall scores 0 or one cell; one cell
  // is that error's scale, and the laser's own noise adds to it.
  double HitSigma(double resolution) const;
};

// The particle filter (see ParticleFilter): KLD-sampling (Fox 2003) keeps between min and max
// particles, enough that the error of the sample-based belief, binned into bin_xy x bin_xy x
// bin_theta cells, stays below kld_err with probability given by the standard normal quantile
// kld_z. Resampling is low-variance and happens when the effective sample size falls below
// resample_threshold * N. The filter updates only after the odometry moved update_min_d metres
// or update_min_a radians. A scan's likelihood is tempered when it would leave fewer than
// min_ess of the effective particles. Recovery (Augmented MCL): random particles, a share
// max(0, 1 - w_fast / (recovery_ratio w_slow)) of the draws, over the free space with
// free_clearance around them, holding kidnap_prior of the weight (alpha_slow 0 disables it).
struct FilterOptions {
  int min_particles = 100;
  int max_particles = 50000;
  double kld_err = 0.01;
  double kld_z = 0.99;
  double bin_xy = 0.5;                             // metres
  double bin_theta = 10 * std::numbers::pi / 180;  // radians
  double update_min_d = 0.2;                       // metres
  double update_min_a = std::numbers::pi / 6;      // radians
  double resample_threshold = 0.5;
  double alpha_slow = 0.001;
  double alpha_fast = 0.1;
  double recovery_ratio = 0.5;  // random particles only once w_fast < ratio * w_slow
  double kidnap_prior = 0.01;   // the prior mass of the random particles (ParticleFilter)
  double min_ess = 0.1;  // tempering: a scan may shrink the effective sample size to no less than
                         // this share of its value before (0: never temper)
  double free_clearance = 0.1;  // metres of free space around a random particle (FreeSpace)
};

// Where the filter starts: a Gaussian around `initial` (standard deviations sx, sy, stheta), or,
// with `global`, particles spread uniformly over the free cells of the map.
struct StartOptions {
  std::optional<core::Pose2> initial;
  double sx = 0.5;
  double sy = 0.5;
  double stheta = std::numbers::pi / 12;
  bool global = false;
  long long skip = 0;  // scans of the log passed over before the first one used
};

// When the localizer trusts its estimate (core::PoseBelief): `converged` once the heaviest
// particle cluster has held at least converged_weight of the weight, with a position standard
// deviation of at most converged_std, and its pose has had at least converged_fit of the scan's
// echoes within fit_distance of an occupied cell, at converged_updates filter updates in a
// row; `lost` when that fit is below lost_fit; `ambiguous` otherwise. fit_distance 0 means
// max(0.1 m, 1.5 map cells): an echo on a wall lands in the wall's cell or the one before it.
struct VerdictOptions {
  double converged_weight = 0.95;
  int converged_updates = 5;
  double converged_std = 0.3;  // metres
  double converged_fit = 0.5;
  double lost_fit = 0.25;
  double fit_distance = 0;  // metres; 0: from the map
};

// Everything an-localize can set.
struct LocalizeOptions {
  MotionOptions motion;
  SensorOptions sensor;
  FilterOptions filter;
  VerdictOptions verdict;
  StartOptions start;
  uint64_t seed = 1;

  // Throws core::UsageError naming the flag of the first bad value.
  void Validate() const;
};

// The command-line flags of LocalizeOptions. The list-valued ones (--initial, --alpha) are kept
// as text and parsed by Finish().
class LocalizeFlags {
 public:
  void Register(CLI::App* app, LocalizeOptions* options);
  // Parses the text flags into the options and validates them; core::UsageError when bad.
  void Finish();

 private:
  LocalizeOptions* options_ = nullptr;
  std::string initial_;
  std::string alpha_ = "0.01,0.002,0.005,0.002";
};

}  // namespace autonav::localize
