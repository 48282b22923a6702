// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <numbers>
#include <string>
#include <vector>

#include "autonav/core/pose2.h"

namespace autonav::core {

// One planar laser scan. Beam k points at start_angle + k * angular_resolution in the laser's
// frame; a reading at or beyond max_range means "no echo". Poses are in the odometry frame, i.e.
// what the robot believed when it took the scan, never ground truth.
struct LaserScan {
  double t = 0;                                        // seconds
  double start_angle = -std::numbers::pi / 2;          // first beam, radians, laser frame
  double fov = std::numbers::pi;                       // angle covered by the beams, radians
  double angular_resolution = std::numbers::pi / 180;  // radians between beams
  double max_range = 8;                                // metres
  double accuracy = 0.01;                              // metres (ROBOTLASER1's field)
  std::vector<double> ranges;                          // metres
  bool has_pose = true;                                // false for RAWLASER1
  Pose2 laser_pose;                                    // the laser's pose
  Pose2 robot_pose;                                    // the robot's (odometry) pose
  double tv = 0;                                       // ROBOTLASER1 velocities, m/s and rad/s
  double rv = 0;

  double BeamAngle(size_t k) const {
    return start_angle + static_cast<double>(k) * angular_resolution;
  }
};

// An odometry reading (CARMEN ODOM): the integrated wheel odometry pose and velocities.
struct OdometryReading {
  double t = 0;
  Pose2 pose;
  double tv = 0;  // m/s
  double rv = 0;  // rad/s
  double accel = 0;
};

// A simulator's ground truth beside the odometry at one instant (CARMEN TRUEPOS).
struct TruePose {
  double t = 0;
  Pose2 truth;
  Pose2 odometry;
};

}  // namespace autonav::core
