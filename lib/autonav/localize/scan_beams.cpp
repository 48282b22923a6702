// SPDX-License-Identifier: MIT
#include "autonav/localize/scan_beams.h"

#include <cmath>

namespace autonav::localize {

ScanBeams PrepareBeams(const core::LaserScan& scan, const SensorOptions& options) {
  ScanBeams b;
  b.mount = scan.has_pose ? core::Between(scan.robot_pose, scan.laser_pose) : core::Pose2{};
  b.range_max = options.range_max > 0 ? options.range_max : scan.max_range;
  const size_t n = scan.ranges.size();
  if (n == 0) return b;
  const size_t want = static_cast<size_t>(options.beams);
  const double stride = want <= 1 || n <= want ? 1.0 : static_cast<double>(n - 1) / (want - 1);
  const size_t count = n <= want ? n : want;
  for (size_t m = 0; m < count; ++m) {
    const size_t k = static_cast<size_t>(std::lround(m * stride));
    const double r = scan.ranges[k];
    ++b.selected;
    if (!std::isfinite(r) || r <= options.range_min) continue;
    const double a = scan.BeamAngle(k);
    const double robot_angle = b.mount.theta + a;
    const bool echo = r < b.range_max;
    b.range.push_back(echo ? r : b.range_max);
    b.angle.push_back(robot_angle);
    b.cos_angle.push_back(std::cos(robot_angle));
    b.sin_angle.push_back(std::sin(robot_angle));
    if (echo) {
      const core::Vec2 e = b.mount.Apply({r * std::cos(a), r * std::sin(a)});
      b.ex.push_back(e.x);
      b.ey.push_back(e.y);
    }
  }
  return b;
}

}  // namespace autonav::localize
