// SPDX-License-Identifier: MIT
#pragma once

#include "autonav/core/laser_scan.h"
#include "autonav/core/pose2.h"
#include "autonav/sim/random.h"

namespace autonav::sim {

// A planar scanning laser; the defaults resemble a SICK LMS 200 on a Pioneer: 181 beams over
// 180 degrees, 8 m range, 5 scans a second, 1 cm range noise.
struct LidarOptions {
  int beams = 181;
  double fov = 180;           // degrees, first beam to last
  double max_range = 8;       // metres; farther surfaces read max_range (no echo)
  double rate = 5;            // scans per second
  core::Pose2 offset;         // the laser's pose in the robot frame (metres, radians)
  double range_noise = 0.01;  // standard deviation of the Gaussian range noise, metres
  double dropout = 0;         // probability that a beam reads 0 (no measurement)
  double max_range_prob = 0;  // probability that a beam reads max_range (a missed echo)

  // Throws core::UsageError naming the bad value.
  void Validate() const;
};

// The laser's geometry and its measurement model. The exact range of a beam comes from a
// RayCaster; Measure() turns it into a reading: a dropout reads 0, a missed echo or a surface
// beyond max_range reads max_range, anything else the range plus Gaussian noise, clamped to
// [0, max_range].
class Lidar {
 public:
  enum class Echo { kReturn, kDropout, kMissed };

  explicit Lidar(const LidarOptions& options);

  const LidarOptions& options() const { return options_; }
  int beams() const { return options_.beams; }
  double max_range() const { return options_.max_range; }
  // Beam k's heading in the laser frame: -fov/2 + k * fov/(beams - 1).
  double BeamAngle(int k) const { return start_ + k * step_; }
  core::Pose2 LaserPose(const core::Pose2& robot) const {
    return core::Compose(robot, options_.offset);
  }
  // Draws whether the next beam returns; one uniform number per beam, whatever the outcome.
  Echo SampleEcho(Random& rng) const;
  double Measure(double range, Echo echo, Random& rng) const {
    return Measure(range, options_.max_range, echo, rng);
  }
  // The same for a beam of another laser whose range is `max_range` (a real log's scans, which
  // an-sim corrupt --world re-simulates with this laser's noise).
  double Measure(double range, double max_range, Echo echo, Random& rng) const;
  // A scan with this laser's angles and range and no readings yet.
  core::LaserScan EmptyScan() const;

 private:
  LidarOptions options_;
  double start_;
  double step_;
};

}  // namespace autonav::sim
