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
              sim::Random::StreamSeed(options.seed, kFilterStream)) {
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
  constexpr int kMinEchoes = 5;
  if (beams.echoes() < kMinEchoes) return -1;
  // The best over the particles, whatever the sensor model thinks of them.
  int best = 0;
  for (const Particle& p : filter_.particles()) {
    int near = 0;
    for (int m = 0; m < beams.echoes(); ++m) {
      int i, j;
      map_.WorldToCell(p.pose.Apply({beams.ex[m], beams.ey[m]}), &i, &j);
      if (!map_.InBounds(i, j)) continue;
      const double d = field_.At(i, j);
      near += d < kFitDistance && d < field_.cap();
    }
    best = std::max(best, near);
  }
  return static_cast<double>(best) / beams.echoes();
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
