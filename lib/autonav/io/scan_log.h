// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "autonav/core/laser_scan.h"

namespace autonav::io {

// The laser scans of a CARMEN log, in log order, each with the odometry pose the robot had: the
// pose in FLASER/ROBOTLASER1, or for RAWLASER1 the latest ODOM before it (laser at the robot's
// origin).
struct ScanLog {
  std::vector<core::LaserScan> scans;
  long long odometry_messages = 0;
  long long skipped_lines = 0;  // unknown messages
  int truncated_line = 0;       // a cut-off last line that was dropped (0: none)
  // The compressed file stops mid-stream: the log holds its lines up to `lines`, the rest is lost.
  bool truncated_data = false;
  int lines = 0;  // lines read
};

// Reads a whole log (plain, .gz or "-"); errors as CarmenLogReader's.
ScanLog ReadScanLog(const std::string& path);
// The same from an uncompressed stream; errors name `source`.
ScanLog ReadScanLog(std::istream& in, const std::string& source);

}  // namespace autonav::io
