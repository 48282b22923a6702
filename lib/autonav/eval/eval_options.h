// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "autonav/eval/map_eval.h"
#include "autonav/eval/trajectory_eval.h"

namespace autonav::eval {

// The flags of `an-eval traj`, registered next to the options they set. Numbers bind directly;
// --align and --converged are kept as text and parsed by Finish().
class TrajectoryFlags {
 public:
  void Register(CLI::App* app, TrajectoryEvalOptions* options);
  // Parses the text flags and validates; core::UsageError naming the flag when one is bad.
  void Finish();

 private:
  TrajectoryEvalOptions* options_ = nullptr;
  std::string align_ = "se2";
  std::string converged_ = "0.3,10";
};

// The flags of `an-eval map`: --tolerance, --transform X,Y,THETA or --align EST_TRAJ TRUTH_TRAJ
// (with --max-dt for the matching).
class MapFlags {
 public:
  void Register(CLI::App* app, MapEvalOptions* options);
  // Parses --transform, or reads the two trajectories of --align and aligns them (their read
  // errors are core::InputError naming the file and line).
  void Finish();

 private:
  MapEvalOptions* options_ = nullptr;
  std::string transform_;
  std::vector<std::string> align_;
  double max_dt_ = TrajectoryEvalOptions{}.max_dt;
};

// Parses "X,Y,THETA" (metres, radians) given to `option`; core::UsageError otherwise.
core::Pose2 ParseTransform(const std::string& text, const std::string& option);

}  // namespace autonav::eval
