// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <utility>
#include <vector>

#include "autonav/sim/corrupt.h"
#include "autonav/sim/explore.h"
#include "autonav/sim/follow.h"
#include "autonav/sim/simulator.h"

namespace autonav::sim {

// The flags of an-sim, registered next to the options they set. Numbers bind directly; the
// list-valued ones (--laser-offset, --odom-alpha, ...) are kept as text and parsed by Finish(),
// which also applies --no-noise. Every flag may also come from a YAML parameter file
// (--params FILE, see ApplyParamFile); the command line wins.
class SimFlags {
 public:
  // Robot, lidar, odometry, clock and seed flags (explore and follow).
  void Register(CLI::App* app, SimOptions* options);
  // Only the odometry noise, the origin and the seed (corrupt).
  void RegisterOdometry(CLI::App* app, OdometryNoise* noise, uint64_t* seed, bool* from_zero);
  // The lidar's measurement noise alone (corrupt --world); --no-noise turns it off too.
  void RegisterScanNoise(CLI::App* app, LidarOptions* lidar);
  // Parses the list flags into the options; core::UsageError when one is malformed.
  void Finish();

  const std::string& params_file() const { return params_file_; }
  // "seed=1 beams=181 ..." for the log's header comment.
  std::string Describe() const;

 private:
  void AddOdometryFlags(CLI::App* app);

  SimOptions* sim_ = nullptr;
  LidarOptions* scan_noise_ = nullptr;
  OdometryNoise* noise_ = nullptr;
  uint64_t* seed_ = nullptr;
  bool* from_zero_ = nullptr;
  std::string laser_offset_ = "0,0,0";
  std::string odom_alpha_;
  std::string odom_scale_;
  std::string odom_step_;
  std::string odom_origin_ = "start";
  bool no_noise_ = false;
  std::string params_file_;
};

// Subcommand options beside the simulation's.
void RegisterExploreFlags(CLI::App* app, ExploreOptions* options, std::vector<std::string>* params);
void RegisterFollowFlags(CLI::App* app, FollowOptions* options);

// Reads a YAML mapping of flag names (without "--") to values, e.g. `beams: 361`,
// `odom-alpha: [0.1, 0.02, 0.1, 0.02]` (a list means its items joined by commas), and sets each
// flag of `app` that the command line did not give, with the same checks. An unknown name, a
// bad value or a file that is no such mapping is a core::InputError naming the line.
void ApplyParamFile(CLI::App* app, const std::string& path);

// Parses "X,Y,THETA" (or "X,Y", heading 0) given to `option`; core::UsageError otherwise.
core::Pose2 ParsePose(const std::string& text, const std::string& option);

}  // namespace autonav::sim
