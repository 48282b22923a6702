// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "autonav/core/pose2.h"
#include "autonav/core/stats.h"
#include "autonav/core/trajectory.h"
#include "autonav/io/carmen_log.h"
#include "autonav/sim/odometry.h"

namespace autonav::sim {

// Replacing the reference poses of a real log by noisy odometry (an-sim corrupt).
struct CorruptOptions {
  OdometryNoise noise;
  uint64_t seed = 1;
  bool from_zero = false;  // odometry starts at (0, 0, 0), not at the first reference pose
  std::string header;      // a comment for the log's first line
};

struct CorruptResult {
  long long scans = 0;               // laser messages with a pose, rewritten
  long long raw_scans = 0;           // RAWLASER1 messages (no pose), copied
  long long params = 0;              // PARAM messages, copied
  long long dropped_odometry = 0;    // ODOM messages of the input (derived from the reference)
  long long dropped_true_poses = 0;  // TRUEPOS messages (ground truth)
  long long skipped = 0;             // unknown messages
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
// core::InputError when the log has no laser message with a pose.
CorruptResult Corrupt(const CorruptOptions& options, io::CarmenLogReader& in,
                      io::CarmenLogWriter& out, core::Trajectory* truth,
                      std::vector<core::Pose2>* readings = nullptr);

void AddCorruptStats(const CorruptResult& result, core::Stats* stats);

}  // namespace autonav::sim
