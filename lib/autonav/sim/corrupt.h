// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "autonav/core/pose2.h"
#include "autonav/core/stats.h"
#include "autonav/core/trajectory.h"
#include "autonav/grid/map.h"
#include "autonav/io/carmen_log.h"
#include "autonav/sim/lidar.h"
#include "autonav/sim/odometry.h"

namespace autonav::sim {

// Replacing the reference poses of a real log by noisy odometry (an-sim corrupt).
struct CorruptOptions {
  OdometryNoise noise;
  uint64_t seed = 1;
  bool from_zero = false;  // odometry starts at (0, 0, 0), not at the first reference pose
  std::string header;      // a comment for the log's first line
  // When set, each scan's ranges are replaced by ones simulated in this world (occupied and
  // unknown cells are solid) from the scan's reference laser pose, with the scan's own beam
  // angles and maximum range and the noise of `lidar` (only its range_noise, dropout and
  // max_range_prob are used): a real trajectory through a world whose every wall is known, so
  // that an estimate can be judged against an exact truth on a real building's geometry.
  const grid::Map* world = nullptr;
  LidarOptions lidar;
};

struct CorruptResult {
  long long scans = 0;               // laser messages with a pose, rewritten
  long long raw_scans = 0;           // RAWLASER1 messages (no pose), copied
  long long params = 0;              // PARAM messages, copied
  long long dropped_odometry = 0;    // ODOM messages of the input (derived from the reference)
  long long dropped_true_poses = 0;  // TRUEPOS messages (ground truth)
  long long skipped = 0;             // unknown messages
  long long simulated_beams = 0;     // with a world: beams whose range was simulated
  double length = 0;                 // metres along the reference
  double final_error = 0;  // metres between the last odometry and reference positions, with the
                           // odometry frame put on the reference at the first scan
};

// Reads a log whose laser poses are a reference trajectory (such as the corrected Radish logs)
// and writes it again with every pose replaced by odometry dead-reckoned along the reference
// with `noise` (the straight line between consecutive scans cut into substeps, see DeadReckon):
// one ODOM line before each laser line, PARAM and RAWLASER1 lines copied, the input's ODOM and
// TRUEPOS lines (they hold the reference) dropped. The reference pose at each scan goes to
// `truth`; the sampled odometry readings, in order, to `readings` when given. Throws
// core::InputError when the log has no laser message with a pose, or (with a world) when a
// reference laser pose lies in a solid cell of the world.
CorruptResult Corrupt(const CorruptOptions& options, io::CarmenLogReader& in,
                      io::CarmenLogWriter& out, core::Trajectory* truth,
                      std::vector<core::Pose2>* readings = nullptr);

void AddCorruptStats(const CorruptResult& result, core::Stats* stats);

}  // namespace autonav::sim
