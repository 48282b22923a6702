// SPDX-License-Identifier: MIT
#include "autonav/localize/localizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "autonav/core/error.h"
#include "autonav/core/format.h"

namespace autonav::localize {
namespace {

using core::FormatFixed;

// Random streams of one seed: the filter's and nothing else yet, kept apart for later users.
constexpr uint64_t kFilterStream = 1;

// The alias search looks at the scans of the last kChainLength updates (about 4 m of driving
// at the default update distance), at most kChainEchoes echoes each; it runs when the estimate
// is about to be trusted and then every kRecheckUpdates updates while it is. An alias the
// scans do not rule out makes the verdict ambiguous, and the filter gets
// particles there (kAliasParticles holding kAliasShare of the weight) so it keeps both until
// the scans tell them apart.
constexpr size_t kChainLength = 150;
constexpr size_t kMinChain = 5;
constexpr int kChainEchoes = 90;
constexpr int kRecheckUpdates = 200;
constexpr size_t kAliasParticles = 300;
constexpr double kAliasShare = 0.5;
// The estimate moved more than this from where the odometry took the last one: another
// hypothesis took over, and the chain starts again.
constexpr double kJump = 0.5;

void CheckInitial(const StartOptions& start, const grid::Map& map, const std::string& map_name) {
  if (!start.initial) return;
  const core::Vec2 p = start.initial->position();
  int i, j;
  map.WorldToCell(p, &i, &j);
  if (map.InBounds(i, j)) return;
  const core::Rect b = map.Bounds();
  throw core::UsageError("--initial: " + FormatFixed(p.x, 3) + "," + FormatFixed(p.y, 3) +
                         " lies outside the map " + map_name + ", which covers x in [" +
                         FormatFixed(b.xmin, 3) + ", " + FormatFixed(b.xmax, 3) + "], y in [" +
                         FormatFixed(b.ymin, 3) + ", " + FormatFixed(b.ymax, 3) + "]");
}

}  // namespace

Localizer::Localizer(const LocalizeOptions& options, const grid::Map& map,
                     const std::string& map_name)
    : options_(options),
      map_(map),
      field_(map, options.sensor.max_dist),
      filter_(options.filter, options.motion, map,
              sim::Random::StreamSeed(options.seed, kFilterStream)),
      fit_distance_(options.verdict.fit_distance > 0 ? options.verdict.fit_distance
                                                     : std::max(0.1, 1.5 * map.resolution())),
      alias_search_(map, field_, fit_distance_) {
  options_.Validate();
  CheckInitial(options_.start, map, map_name);
  if (!field_.has_obstacles()) {
    throw core::InputError(map_name, 0, "the map has no occupied cell to localize against");
  }
}

void Localizer::Start(const core::LaserScan& scan) {
  const StartOptions& s = options_.start;
  if (s.global) {
    filter_.InitGlobal();
  } else {
    filter_.InitGaussian(*s.initial, s.sx, s.sy, s.stheta);
  }
  const double range_max =
      options_.sensor.range_max > 0 ? options_.sensor.range_max : scan.max_range;
  model_ = MakeSensorModel(options_.sensor, map_, field_, range_max);
  started_ = true;
}

double Localizer::Fit(const ScanBeams& beams) const {
  // The best over the particles, whatever the sensor model thinks of them.
  double best = -1;
  for (const Particle& p : filter_.particles()) {
    best = std::max(best, FitAt(p.pose, beams, kFitDistance));
  }
  return best;
}

double Localizer::FitAt(const core::Pose2& pose, const ScanBeams& beams, double distance) const {
  constexpr int kMinEchoes = 5;
  if (beams.echoes() < kMinEchoes) return -1;
  int near = 0;
  for (int m = 0; m < beams.echoes(); ++m) {
    int i, j;
    map_.WorldToCell(pose.Apply({beams.ex[m], beams.ey[m]}), &i, &j);
    if (!map_.InBounds(i, j)) continue;
    const double d = field_.At(i, j);
    near += d < distance && d < field_.cap();
  }
  return static_cast<double>(near) / beams.echoes();
}

void Localizer::Remember(const ScanBeams& beams, const core::Pose2& estimate,
                         const core::Pose2& odometry) {
  if (!chain_.empty()) {
    const core::Pose2 moved =
        core::Compose(chain_.back().pose, core::Between(last_update_odometry_, odometry));
    if (std::hypot(moved.x - estimate.x, moved.y - estimate.y) > kJump) chain_.clear();
  }
  ChainScan scan;
  const int n = beams.echoes();
  const int take = std::min(n, kChainEchoes);
  for (int k = 0; k < take; ++k) {
    const int m = n * k / take;
    scan.echoes.push_back({beams.ex[m], beams.ey[m]});
    if (k % 3 == 0) scan.sparse.push_back(scan.echoes.back());
  }
  scan.pose = estimate;
  chain_.push_back(std::move(scan));
  if (chain_.size() > kChainLength) chain_.pop_front();
}

core::PoseBelief Localizer::Judge(const PoseEstimate& e, double fit,
                                  std::optional<AliasResult>* alias) {
  const VerdictOptions& v = options_.verdict;
  // The position spread: the larger eigenvalue of the cluster's xy covariance.
  const core::PoseCovariance& c = e.covariance;
  const double half_trace = 0.5 * (c.xx + c.yy);
  const double spread =
      std::sqrt(std::max(0.0, half_trace + std::hypot(0.5 * (c.xx - c.yy), c.xy)));
  // A scan with too few echoes to judge (fit -1) neither makes nor breaks the streak.
  const bool fits = fit < 0 ? streak_ > 0 : fit >= v.converged_fit;
  const bool good = e.weight >= v.converged_weight && spread <= v.converged_std && fits;
  streak_ = good ? streak_ + 1 : 0;
  ++since_check_;
  // About to be trusted, or trusted for a while: is there another place that fits as well?
  if (streak_ >= v.converged_updates &&
      (streak_ == v.converged_updates || since_check_ >= kRecheckUpdates) &&
      chain_.size() >= kMinChain) {
    since_check_ = 0;
    // Where the aliases found before are now: moved by the odometry since.
    std::vector<core::Pose2> known;
    for (const auto& [pose, odometry] : aliases_) {
      known.push_back(core::Compose(pose, core::Between(odometry, odometry_)));
    }
    *alias = alias_search_.Search(chain_, known);
    // Only the last search's alias is kept: one the evidence ruled out is forgotten.
    aliases_.clear();
    if ((*alias)->alias) {
      aliases_.push_back({*(*alias)->alias, odometry_});
      streak_ = 0;
      // The alias' pose now: the chain's last pose moved as the search moved the chain.
      filter_.AddHypothesis(*(*alias)->alias, 0.1, 0.05, kAliasParticles, kAliasShare);
    }
  }
  core::PoseBelief b;
  b.hypotheses = e.hypotheses;
  b.best_weight = e.weight;
  using Status = core::PoseBelief::Status;
  if (streak_ >= v.converged_updates) {
    b.status = Status::kConverged;
  } else if (fit >= 0 && fit < v.lost_fit && spread <= v.converged_std) {
    // One concentrated hypothesis that does not fit: not a belief still spread over many places.
    b.status = Status::kLost;
  } else {
    b.status = Status::kAmbiguous;
  }
  return b;
}

ScanResult Localizer::Process(const core::LaserScan& scan, std::vector<Particle>* cloud) {
  ScanResult r;
  const bool first = !started_;
  if (first) Start(scan);
  const core::Pose2 delta = core::Between(last_update_odometry_, scan.robot_pose);
  r.updated = first || std::hypot(delta.x, delta.y) >= options_.filter.update_min_d ||
              std::abs(delta.theta) >= options_.filter.update_min_a;
  if (r.updated) {
    if (!first) r.injected = filter_.Predict(delta);
    const ScanBeams beams = PrepareBeams(scan, options_.sensor);
    filter_.Correct(*model_, beams);
    if (first && !options_.start.global) r.fit = Fit(beams);
    if (cloud) *cloud = filter_.particles();
    const PoseEstimate e = filter_.Estimate();
    estimate_ = e.mean;
    covariance_ = e.covariance;
    clusters_ = e.clusters;
    particles_ = filter_.size();
    best_fit_ = FitAt(e.mean, beams, fit_distance_);
    Remember(beams, e.mean, scan.robot_pose);
    odometry_ = scan.robot_pose;
    belief_ = Judge(e, best_fit_, &r.alias_check);
    if (r.alias_check && r.alias_check->alias) belief_.best_weight = filter_.Estimate().weight;
    last_update_odometry_ = scan.robot_pose;
  } else if (cloud) {
    *cloud = filter_.particles();
  }
  // Between updates the estimate follows the odometry, as amcl's published pose does.
  const core::Pose2 now =
      core::Compose(estimate_, core::Between(last_update_odometry_, scan.robot_pose));
  r.pose = {scan.t, now.x, now.y, now.theta};
  r.covariance = covariance_;
  r.particles = particles_;
  r.clusters = clusters_;
  r.belief = belief_;
  r.best_fit = best_fit_;
  return r;
}

LocalizeResult Localize(const LocalizeOptions& options, const grid::Map& map,
                        const std::string& map_name, io::CarmenLogReader& log,
                        const LocalizeHooks& hooks) {
  Localizer localizer(options, map, map_name);
  LocalizeResult result;
  const auto clock = std::chrono::steady_clock::now();
  io::CarmenMessage m;
  std::vector<Particle> cloud;
  while (log.Next(&m)) {
    if (m.kind != io::CarmenMessage::Kind::kLaser || !m.laser.has_pose) continue;
    if (result.skipped_scans < options.start.skip) {
      ++result.skipped_scans;
      continue;
    }
    const long long index = result.scans++;
    const bool want = hooks.want_cloud && hooks.cloud && hooks.want_cloud(index, m.laser.t);
    const ScanResult r = localizer.Process(m.laser, want ? &cloud : nullptr);
    if (index == 0) {
      result.first_fit = r.fit;
      if (r.fit >= 0 && r.fit < kMinFit) {
        throw core::InputError(
            log.source(), m.line,
            "the first scan does not fit the map near the start: " + FormatFixed(100 * r.fit, 0) +
                "% of its echoes end within " + FormatFixed(Localizer::kFitDistance, 1) +
                " m of an occupied cell at the particle " +
                "that fits best (wrong map, or --initial far off?)");
      }
    }
    if (want) hooks.cloud(m.laser.t, cloud);
    if (r.updated) {
      ++result.updates;
      result.particle_updates += static_cast<double>(r.particles);
    }
    if (r.injected >= 0) {
      ++result.resamples;
      result.injected += r.injected;
    }
    result.trajectory.poses.push_back(r.pose);
    result.trajectory.covariances.push_back(r.covariance);
    result.trajectory.beliefs.push_back(r.belief);
    const bool converged = r.belief.status == core::PoseBelief::Status::kConverged;
    if (!converged) result.converged_from = -1;
    if (converged && result.converged_from < 0) result.converged_from = index;
    result.lost_scans += r.belief.status == core::PoseBelief::Status::kLost;
    if (r.alias_check) {
      ++result.alias_searches;
      result.aliases += r.alias_check->alias.has_value();
      result.last_alias = r.alias_check;
    }
    if (hooks.progress) hooks.progress(index, r);
  }
  if (result.scans == 0) {
    const std::string what =
        result.skipped_scans > 0
            ? "--skip " + std::to_string(options.start.skip) + ": the log has only " +
                  std::to_string(result.skipped_scans) + " laser scans with a pose"
            : "no laser scan with an odometry pose (FLASER or ROBOTLASER1)";
    throw core::InputError(log.source(), 0, what);
  }
  result.final_particles = localizer.filter().particles();
  result.loop_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock).count();
  return result;
}

}  // namespace autonav::localize
