// SPDX-License-Identifier: MIT
#include "autonav/io/scan_log.h"

#include "autonav/io/carmen_log.h"

namespace autonav::io {

ScanLog ReadScanLog(const std::string& path) {
  CarmenLogInput input(path);
  ScanLog log = ReadScanLog(input.stream(), input.name());
  log.truncated_data = input.truncated();
  return log;
}

ScanLog ReadScanLog(std::istream& in, const std::string& source) {
  CarmenLogReader reader(in, source);
  ScanLog log;
  CarmenMessage m;
  bool have_odometry = false;
  core::Pose2 odometry;
  while (reader.Next(&m)) {
    if (m.kind == CarmenMessage::Kind::kOdometry) {
      ++log.odometry_messages;
      have_odometry = true;
      odometry = m.odometry.pose;
    } else if (m.kind == CarmenMessage::Kind::kLaser) {
      core::LaserScan scan = m.laser;
      if (!scan.has_pose && have_odometry) {
        scan.robot_pose = scan.laser_pose = odometry;
        scan.has_pose = true;
      }
      log.scans.push_back(std::move(scan));
    }
  }
  log.skipped_lines = reader.skipped();
  log.truncated_line = reader.truncated_line();
  log.lines = reader.line();
  return log;
}

}  // namespace autonav::io
