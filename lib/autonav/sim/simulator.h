// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "autonav/core/laser_scan.h"
#include "autonav/core/trajectory.h"
#include "autonav/io/carmen_log.h"
#include "autonav/sim/lidar.h"
#include "autonav/sim/odometry.h"
#include "autonav/sim/random.h"
#include "autonav/sim/world.h"

namespace autonav::sim {

// Everything a simulated drive shares: the robot, its lidar and odometry, and the clock.
struct SimOptions {
  RobotOptions robot;
  LidarOptions lidar;
  OdometryNoise odometry;
  double odom_rate = 10;  // ODOM messages per second
  double dt = 0.01;       // seconds per physics and control step
  uint64_t seed = 1;
  bool odom_from_zero = false;  // odometry frame starts at (0, 0, 0), not at the true start

  void Validate() const;  // throws core::UsageError
  // Refuses a run of more than kMaxSteps steps of dt (a tiny --dt under a long --duration never
  // ended); `what` names the duration's source.
  void CheckSteps(double duration, const std::string& what) const;
  static constexpr double kMaxSteps = 1e8;
  // Turns off range noise, dropouts, missed echoes and odometry error.
  void NoiseOff();
};

// Receives what the simulated beams reveal, in cells of the world map: every cell a returning
// beam crossed, and the solid cell it ended on.
class ScanObserver {
 public:
  virtual ~ScanObserver() = default;
  virtual void Seen(int i, int j) = 0;
  virtual void Hit(int i, int j) = 0;
};

// The simulation loop shared by explore and follow. Each Step() applies a command (speed and
// turn rate, limited by the robot's speed and acceleration), moves the true pose by an exact arc
// unless the robot's disc would touch a solid cell (then it only turns: the step is "blocked"),
// advances the odometry and writes, when due, ODOM and FLASER lines whose poses are odometry.
// The true pose at every scan goes to `truth`.
class Simulator {
 public:
  struct Events {
    bool scan = false;     // a new scan was taken after this step
    bool blocked = false;  // the translation of this step would have collided
  };

  Simulator(const SimOptions& options, const World& world, const core::Pose2& start,
            io::CarmenLogWriter* log, core::Trajectory* truth, ScanObserver* observer = nullptr);

  // Writes the PARAM lines and the odometry and scan at t = 0.
  void Start();
  Events Step(double v, double w);

  double time() const { return static_cast<double>(steps_) * options_.dt; }
  const core::Pose2& truth() const { return truth_; }
  core::Pose2 odometry() const { return odometry_.Pose(truth_); }
  double v() const { return v_; }
  double w() const { return w_; }
  // The latest scan as the robot got it (measured ranges, odometry poses), and its exact ranges.
  const core::LaserScan& scan() const { return scan_; }
  const std::vector<double>& true_ranges() const { return true_ranges_; }
  const Lidar& lidar() const { return lidar_; }
  const SimOptions& options() const { return options_; }

  long long scans() const { return scans_; }
  long long odometry_messages() const { return odometry_messages_; }
  double distance() const { return distance_; }  // metres driven (truth)
  long long blocked_steps() const { return blocked_steps_; }

 private:
  void TakeScan();
  void WriteOdometry();

  SimOptions options_;
  const World& world_;
  Lidar lidar_;
  io::CarmenLogWriter* log_;
  core::Trajectory* truth_log_;
  ScanObserver* observer_;
  Random lidar_rng_;
  Random odometry_rng_;
  core::Pose2 truth_;
  OdometryTracker odometry_;
  double v_ = 0, w_ = 0;
  long long steps_ = 0;
  long long scans_ = 0, odometry_messages_ = 0, blocked_steps_ = 0;
  double distance_ = 0;
  core::Pose2 last_odom_pose_;
  double last_odom_t_ = 0;
  core::LaserScan scan_;
  std::vector<double> true_ranges_;
};

}  // namespace autonav::sim
