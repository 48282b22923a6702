// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include "autonav/grid/map.h"
#include "autonav/localize/kld.h"
#include "autonav/localize/localize_options.h"
#include "autonav/localize/motion_model.h"
#include "autonav/localize/sensor_model.h"
#include "autonav/sim/random.h"

namespace autonav::localize {

// Uniform random poses over the free space where the robot can stand, for global localization
// and for the recovery's random particles: the free cells whose whole square of half-side
// `clearance` is free (so the thin free rays that long beams leave beyond the walls of a
// mapped building do not draw most samples), or all free cells if none qualifies. Position
// uniform in the cell, heading uniform.
class FreeSpace {
 public:
  FreeSpace(const grid::Map& map, double clearance);
  bool empty() const { return cells_.empty(); }
  size_t cells() const { return cells_.size(); }
  core::Pose2 Sample(sim::Random& rng) const;

 private:
  const grid::Map& map_;
  std::vector<uint32_t> cells_;  // j * width + i of every cell that qualifies
};

// What one measurement update did.
struct CorrectionInfo {
  double ess = 0;                   // effective sample size after the update
  double mean_beam_likelihood = 0;  // the recovery's w_avg: the prior-weighted mean over the
                                    // particles of the per-beam (geometric mean) likelihood
  int beams = 0;                    // beams scored
  double beta = 1;  // the exponent the likelihood was tempered with (1: not tempered)
};

// Monte Carlo localization with KLD-sampling (Fox 2003). A correction weighs the particles by a
// sensor model, tempered when one scan would leave too few effective particles (min_ess), and
// normalizes the weights. When the effective sample size then falls below resample_threshold * N
// (or the sample is larger than KLD-sampling needs, or the recovery wants random particles), the
// next prediction resamples: low-variance resampling draws from the weighted set, every draw is
// moved by the motion model, and the sample grows until it holds the KLD bound for the bins
// that the *moved* particles fill (so the count follows the spread of the predicted belief, as
// in Fox's algorithm, not that of the collapsed resampled set). Augmented MCL's random
// particles are then added on top (see AddRandomParticles). Without resampling, weights carry
// over.
class ParticleFilter {
 public:
  ParticleFilter(const FilterOptions& filter, const MotionOptions& motion, const grid::Map& map,
                 uint64_t seed);
  ParticleFilter(const ParticleFilter&) = delete;
  ParticleFilter& operator=(const ParticleFilter&) = delete;

  // Particles around `mean` with independent Gaussian x, y, heading, as many as KLD-sampling
  // asks for the bins they fill.
  void InitGaussian(const core::Pose2& mean, double sx, double sy, double stheta);
  // max_particles particles uniform over the free space (the map must have free cells).
  void InitGlobal();

  // Moves the particles by noisy samples of the odometry motion `delta` (robot frame),
  // resampling first when the last correction asked for it. Returns the number of random
  // particles injected, or -1 when it did not resample.
  long long Predict(const core::Pose2& delta);
  // Multiplies the weights by the likelihood of `beams` and normalizes them; updates the
  // recovery's running averages and decides whether the next prediction resamples. A scan with
  // no scored beam changes nothing.
  CorrectionInfo Correct(const SensorModel& model, const ScanBeams& beams);

  // Adds `count` particles around `pose` (Gaussian, standard deviations sxy and stheta) that
  // hold `share` of the weight afterwards: a place the filter must keep considering.
  void AddHypothesis(const core::Pose2& pose, double sxy, double stheta, size_t count,
                     double share);

  // The estimate of the heaviest cluster.
  PoseEstimate Estimate() const { return BestClusterEstimate(particles_, cluster_bins_); }
  const std::vector<Particle>& particles() const { return particles_; }
  size_t size() const { return particles_.size(); }
  bool resample_pending() const { return resample_pending_; }
  // max(0, 1 - w_fast / (recovery_ratio w_slow)), 0 when recovery is off.
  double InjectionProbability() const;
  double EffectiveSampleSize() const;

 private:
  // Resampling's draws of about n particles from the weighted set into drawn_, each moved by
  // `step`, every hypothesis keeping its weight (clusters_ and members_ describe the set).
  void DrawMoved(size_t n, const MotionStep& step);
  // Low-variance draws of n particles from the particles `members`, moved by `step`, carrying
  // `mass` between them (a draw whose move crossed an occupied cell carries less).
  void DrawFrom(const std::vector<size_t>& members, size_t n, double mass, const MotionStep& step);
  static void Normalize(std::vector<Particle>* particles);
  long long Resample(const MotionStep& step);
  // After drawing: random particles with the recovery's probability p, p `most` of them (at
  // most `most` particles in all), weighted so that they hold kidnap_prior of the mass.
  long long AddRandomParticles(size_t most);
  // The recovery's w_avg for this correction (log_likelihood_ holds the scan's).
  double MeanBeamLikelihood(int beams) const;
  void UpdateAverages(double mean_beam_likelihood);
  // weight *= likelihood^beta, normalized (log_likelihood_ is overwritten).
  void Reweight(double beta);
  // The effective sample size of the weights times likelihood^beta.
  double TemperedEss(double beta) const;
  // The exponent beta in (0, 1] for this correction: 1 unless the likelihood would shrink the
  // effective sample size below min_ess times its value before, then the largest beta that
  // does not (adaptive tempering, as in annealed sequential Monte Carlo).
  double Temper() const;

  FilterOptions options_;
  MotionModel motion_;
  const grid::Map& map_;
  FreeSpace free_;
  PoseBins bins_;          // KLD-sampling's histogram
  PoseBins cluster_bins_;  // the clustering's (amcl's 0.5 m, 10 degrees)
  sim::Random rng_;
  std::vector<Particle> particles_;
  std::vector<Particle> drawn_;
  Clusters clusters_;                         // of particles_, at a resampling
  std::vector<std::vector<size_t>> members_;  // the particles of each of clusters_
  std::vector<uint8_t> injected_;  // per particle: drawn at random at the last resampling
  std::vector<double> log_likelihood_;
  double log_w_slow_ = 0;  // log of the recovery's running sums (see Correct)
  double log_w_fast_ = 0;
  long long corrections_ = 0;
  bool averages_set_ = false;
  bool resample_pending_ = false;
};

}  // namespace autonav::localize
