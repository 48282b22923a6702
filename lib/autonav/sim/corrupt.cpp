// SPDX-License-Identifier: MIT
#include "autonav/sim/corrupt.h"

#include <cmath>
#include <optional>

#include "autonav/core/error.h"
#include "autonav/core/format.h"
#include "autonav/sim/random.h"
#include "autonav/sim/ray_caster.h"

namespace autonav::sim {
namespace {

// The same streams as the simulator's lidar and odometry, so one seed means one noise in both.
constexpr uint64_t kLidarStream = 1;
constexpr uint64_t kOdometryStream = 2;

// Replaces the ranges of `scan` by the world's, seen from its (reference) laser pose.
void SimulateRanges(const RayCaster& caster, const Lidar& lidar, Random& rng,
                    const io::CarmenLogReader& in, core::LaserScan* scan) {
  const core::Pose2& laser = scan->laser_pose;
  int i, j;
  caster.map().WorldToCell(laser.position(), &i, &j);
  if (caster.Blocked(i, j)) {
    throw core::InputError(in.source(), in.line(),
                           "the reference laser pose " + core::FormatFixed(laser.x) + "," +
                               core::FormatFixed(laser.y) + " lies in a solid cell of the world");
  }
  for (size_t k = 0; k < scan->ranges.size(); ++k) {
    const Lidar::Echo echo = lidar.SampleEcho(rng);
    const double range =
        caster.Cast(laser.position(), laser.theta + scan->BeamAngle(k), scan->max_range);
    scan->ranges[k] = lidar.Measure(range, scan->max_range, echo, rng);
  }
  scan->accuracy = lidar.options().range_noise;
}

}  // namespace

CorruptResult Corrupt(const CorruptOptions& options, io::CarmenLogReader& in,
                      io::CarmenLogWriter& out, core::Trajectory* truth,
                      std::vector<core::Pose2>* readings) {
  options.noise.Validate();
  Random rng(Random::StreamSeed(options.seed, kOdometryStream));
  Random lidar_rng(Random::StreamSeed(options.seed, kLidarStream));
  std::optional<RayCaster> caster;
  if (options.world) caster.emplace(*options.world, true);
  const Lidar lidar(options.lidar);
  if (!options.header.empty()) out.Comment(options.header);
  CorruptResult result;
  io::CarmenMessage m;
  core::Pose2 reference, odometry, last_odometry, align;
  double last_t = 0;
  while (in.Next(&m)) {
    using Kind = io::CarmenMessage::Kind;
    if (m.kind == Kind::kParam) {
      out.Param(m.param_name, m.param_value);
      ++result.params;
      continue;
    }
    if (m.kind == Kind::kOdometry || m.kind == Kind::kTruePos) {
      ++(m.kind == Kind::kOdometry ? result.dropped_odometry : result.dropped_true_poses);
      continue;
    }
    core::LaserScan& scan = m.laser;
    if (!scan.has_pose) {
      out.Laser(scan);
      ++result.raw_scans;
      continue;
    }
    const core::Pose2 next = scan.robot_pose;
    const core::Pose2 mount = core::Between(scan.robot_pose, scan.laser_pose);
    if (result.scans == 0) {
      odometry = options.from_zero ? core::Pose2{} : next;
      last_odometry = odometry;
      align = core::Compose(next, core::Inverse(odometry));  // odometry frame -> reference frame
    } else {
      result.length += std::hypot(next.x - reference.x, next.y - reference.y);
      odometry = DeadReckon(reference, next, odometry, options.noise, rng, readings);
    }
    core::OdometryReading reading{scan.t, odometry, 0, 0, 0};
    if (result.scans > 0 && scan.t > last_t) {
      const core::Pose2 d = core::Between(last_odometry, odometry);
      reading.tv = d.x / (scan.t - last_t);
      reading.rv = d.theta / (scan.t - last_t);
    }
    out.Odometry(reading);
    if (truth) truth->poses.push_back({scan.t, next.x, next.y, core::NormalizeAngle(next.theta)});
    if (caster) {
      SimulateRanges(*caster, lidar, lidar_rng, in, &scan);
      result.simulated_beams += static_cast<long long>(scan.ranges.size());
    }
    scan.robot_pose = odometry;
    scan.laser_pose = core::Compose(odometry, mount);
    out.Laser(scan);
    reference = next;
    last_odometry = odometry;
    last_t = scan.t;
    ++result.scans;
  }
  result.skipped = in.skipped();
  if (result.scans == 0) {
    throw core::InputError(in.source(), 0,
                           "no FLASER or ROBOTLASER1 line with a pose: no reference to corrupt");
  }
  const core::Pose2 aligned = core::Compose(align, odometry);
  result.final_error = std::hypot(aligned.x - reference.x, aligned.y - reference.y);
  return result;
}

void AddCorruptStats(const CorruptResult& r, core::Stats* stats) {
  stats->Set("scans", r.scans);
  stats->Set("raw_scans", r.raw_scans);
  stats->Set("params", r.params);
  stats->Set("dropped_odometry", r.dropped_odometry);
  stats->Set("dropped_true_poses", r.dropped_true_poses);
  stats->Set("skipped", r.skipped);
  stats->Set("simulated_beams", r.simulated_beams);
  stats->Set("length", r.length);
  stats->Set("final_error", r.final_error);
}

}  // namespace autonav::sim
