// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "autonav/core/pose2.h"
#include "autonav/core/stats.h"
#include "autonav/core/trajectory.h"
#include "autonav/eval/error_summary.h"

namespace autonav::eval {

// How the estimate is brought into the truth frame before the absolute errors (docs/eval.md).
enum class Alignment {
  kSe2,   // the least-squares rigid transform of the matched positions (AlignSe2)
  kNone,  // compared as given: the estimate is already in the truth frame
};
const char* AlignmentName(Alignment a);

// The parameters of EvaluateTrajectory, set by `an-eval traj` flags of the same names.
struct TrajectoryEvalOptions {
  double max_dt = 0.02;  // s: the largest time gap of a matched pair (--max-dt)
  Alignment align = Alignment::kSe2;
  int delta = 1;                  // RPE pairs (k, k + delta) of matched poses (--delta)
  double converged_trans = 0.3;   // m  } thresholds of "converged" (--converged D,A)
  double converged_rot_deg = 10;  // deg}
  double lost_trans = 0.5;        // m: "lost track" beyond this error (--lost)

  // core::UsageError naming the flag when a value is out of range.
  void Validate() const;
};

// The names that errors give for the two inputs.
struct SourceNames {
  std::string estimate = "estimate";
  std::string truth = "truth";
};

// One estimate pose and the truth pose nearest to it in time.
struct MatchedPair {
  int estimate = 0;  // index into the estimate's poses
  int truth = 0;     // index into the truth's poses
};

// Matches each estimate pose, in file order, to the truth pose nearest in time when they are at
// most max_dt apart (plus 1 ns, so that decimal times such as 0.1 and 0.12 with max_dt 0.02
// match); unmatched estimates are left out. Times may step back in either file. Among truth
// poses equally near in time the one nearest in index to the successor of the previous match
// wins (the first one for the first match), then the lower index.
std::vector<MatchedPair> MatchByTime(const core::Trajectory& estimate,
                                     const core::Trajectory& truth, double max_dt);

// The absolute error of one matched pose, after alignment.
struct PoseError {
  double t = 0;         // the estimate's time
  double trans = 0;     // m: |p_est' - p_truth|
  double rot = 0;       // rad: |normalize(theta_est' - theta_truth)|, in [0, pi]
  core::Pose2 aligned;  // the estimate pose after alignment
};

// When the errors settle: `index` (of the matched sequence) is the first pose from which every
// later one is within the --converged thresholds, `t` its time after the first matched pose.
// `lost` counts the matched poses, from the first one within the thresholds on, whose
// translation error exceeds --lost.
struct Convergence {
  bool converged = false;  // false when the last pose is outside the thresholds
  int index = -1;
  double t = 0;
  long long lost = 0;
};

Convergence FindConvergence(const std::vector<PoseError>& errors,
                            const TrajectoryEvalOptions& options);

// The outcome of EvaluateTrajectory; angles in radians.
struct TrajectoryEval {
  long long matched = 0;
  long long unmatched = 0;
  Alignment align = Alignment::kSe2;
  core::Pose2 transform;  // maps estimate-frame points into the truth frame
  std::vector<PoseError> poses;
  ErrorSummary ate_trans, ate_rot;
  int delta = 1;
  ErrorSummary rpe_trans, rpe_rot;
  Convergence convergence;
};

// Absolute and relative pose errors of `estimate` against `truth` (docs/eval.md). Throws
// core::InputError naming both files when no estimate pose matches a truth pose.
TrajectoryEval EvaluateTrajectory(const core::Trajectory& estimate, const core::Trajectory& truth,
                                  const TrajectoryEvalOptions& options,
                                  const SourceNames& names = {});

// Only the transform: the se2 alignment of the time-matched positions (same errors as above).
core::Pose2 AlignTrajectories(const core::Trajectory& estimate, const core::Trajectory& truth,
                              double max_dt, const SourceNames& names = {});

// The summary of `e` in its documented key order (docs/eval.md): distances in metres, angles in
// degrees, converged_t and converged_index "never" when not converged, undefined RPE values NaN.
core::Stats TrajectoryStats(const TrajectoryEval& e);

}  // namespace autonav::eval
