// SPDX-License-Identifier: MIT
#include "autonav/sim/lidar.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "autonav/core/error.h"
#include "autonav/core/format.h"

namespace autonav::sim {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw core::UsageError(what);
}

}  // namespace

void LidarOptions::Validate() const {
  Require(beams >= 1 && beams <= 100000, "--beams must be between 1 and 100000");
  Require(fov > 0 && fov <= 360, "--fov must be in (0, 360] degrees");
  Require(max_range > 0, "--max-range must be positive");
  Require(rate > 0, "--rate must be positive");
  Require(range_noise >= 0, "--range-noise must be >= 0");
  Require(dropout >= 0 && dropout <= 1, "--dropout must be a probability in [0, 1]");
  Require(max_range_prob >= 0 && max_range_prob <= 1,
          "--max-range-prob must be a probability in [0, 1]");
  Require(dropout + max_range_prob <= 1, "--dropout plus --max-range-prob must not exceed 1");
}

Lidar::Lidar(const LidarOptions& options) : options_(options) {
  options_.Validate();
  const double fov = options_.fov * std::numbers::pi / 180;
  step_ = options_.beams > 1 ? fov / (options_.beams - 1) : 0;
  start_ = options_.beams > 1 ? -fov / 2 : 0;
}

Lidar::Echo Lidar::SampleEcho(Random& rng) const {
  if (options_.dropout <= 0 && options_.max_range_prob <= 0) return Echo::kReturn;
  double u = rng.Uniform();
  if (u < options_.dropout) return Echo::kDropout;
  if (u < options_.dropout + options_.max_range_prob) return Echo::kMissed;
  return Echo::kReturn;
}

double Lidar::Measure(double range, double max_range, Echo echo, Random& rng) const {
  if (echo == Echo::kDropout) return 0;
  if (echo == Echo::kMissed || range >= max_range) return max_range;
  return std::clamp(range + rng.Normal(options_.range_noise), 0.0, max_range);
}

core::LaserScan Lidar::EmptyScan() const {
  core::LaserScan scan;
  scan.start_angle = start_;
  scan.fov = step_ * (options_.beams - 1);
  scan.angular_resolution = options_.beams > 1 ? step_ : 0;
  scan.max_range = options_.max_range;
  scan.accuracy = options_.range_noise;
  scan.ranges.assign(static_cast<size_t>(options_.beams), 0.0);
  return scan;
}

}  // namespace autonav::sim
