// SPDX-License-Identifier: MIT
#include "autonav/eval/trajectory_eval.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "autonav/core/error.h"
#include "autonav/core/format.h"
#include "autonav/core/time_match.h"
#include "autonav/eval/se2_alignment.h"

namespace autonav::eval {
namespace {

constexpr double kDeg = 180 / std::numbers::pi;

core::Pose2 PoseOf(const core::TimedPose& p) { return {p.x, p.y, p.theta}; }

std::vector<MatchedPair> MatchOrFail(const core::Trajectory& estimate,
                                     const core::Trajectory& truth, double max_dt,
                                     const SourceNames& names) {
  std::vector<MatchedPair> pairs = MatchByTime(estimate, truth, max_dt);
  if (pairs.empty()) {
    throw core::InputError(names.estimate, 0,
                           "none of its " + std::to_string(estimate.poses.size()) +
                               " poses is within --max-dt " + core::FormatFixed(max_dt) +
                               " s of a pose of " + names.truth + " (" +
                               std::to_string(truth.poses.size()) + " poses)");
  }
  return pairs;
}

core::Pose2 AlignPairs(const core::Trajectory& estimate, const core::Trajectory& truth,
                       const std::vector<MatchedPair>& pairs) {
  std::vector<core::Vec2> from, to;
  for (const MatchedPair& m : pairs) {
    from.push_back({estimate.poses[m.estimate].x, estimate.poses[m.estimate].y});
    to.push_back({truth.poses[m.truth].x, truth.poses[m.truth].y});
  }
  return AlignSe2(from, to);
}

// E = Between(T_k, T_k+d)^-1 o Between(E_k, E_k+d) for the matched pairs d apart, on the poses as
// given (a rigid alignment does not change relative motions).
void RelativeErrors(const core::Trajectory& estimate, const core::Trajectory& truth,
                    const std::vector<MatchedPair>& pairs, int delta, TrajectoryEval* e) {
  std::vector<double> trans, rot;
  for (size_t k = 0; k + delta < pairs.size(); ++k) {
    const MatchedPair &a = pairs[k], &b = pairs[k + delta];
    core::Pose2 dt = core::Between(PoseOf(truth.poses[a.truth]), PoseOf(truth.poses[b.truth]));
    core::Pose2 de =
        core::Between(PoseOf(estimate.poses[a.estimate]), PoseOf(estimate.poses[b.estimate]));
    core::Pose2 err = core::Compose(core::Inverse(dt), de);
    trans.push_back(std::hypot(err.x, err.y));
    rot.push_back(std::fabs(err.theta));
  }
  e->rpe_trans = Summarize(trans);
  e->rpe_rot = Summarize(std::move(rot));
}

}  // namespace

const char* AlignmentName(Alignment a) { return a == Alignment::kSe2 ? "se2" : "none"; }

void TrajectoryEvalOptions::Validate() const {
  if (!(max_dt >= 0)) throw core::UsageError("--max-dt must be >= 0");
  if (delta < 1) throw core::UsageError("--delta must be >= 1");
  if (!(converged_trans >= 0) || !(converged_rot_deg >= 0)) {
    throw core::UsageError("--converged: D and A must be >= 0");
  }
  if (!(lost_trans >= 0)) throw core::UsageError("--lost must be >= 0");
}

std::vector<MatchedPair> MatchByTime(const core::Trajectory& estimate,
                                     const core::Trajectory& truth, double max_dt) {
  std::vector<double> times;
  times.reserve(estimate.poses.size());
  for (const core::TimedPose& p : estimate.poses) times.push_back(p.t);
  const std::vector<int> match = core::MatchTimes(times, truth.poses, max_dt);
  std::vector<MatchedPair> pairs;
  for (size_t k = 0; k < match.size(); ++k)
    if (match[k] >= 0) pairs.push_back({static_cast<int>(k), match[k]});
  return pairs;
}

Convergence FindConvergence(const std::vector<PoseError>& errors,
                            const TrajectoryEvalOptions& options) {
  const double max_rot = options.converged_rot_deg / kDeg;
  auto within = [&](const PoseError& p) {
    return p.trans <= options.converged_trans && p.rot <= max_rot;
  };
  Convergence c;
  size_t k = errors.size();
  while (k > 0 && within(errors[k - 1])) --k;
  if (k < errors.size()) {
    c.converged = true;
    c.index = static_cast<int>(k);
    c.t = errors[k].t - errors.front().t;
  }
  auto first = std::find_if(errors.begin(), errors.end(), within);
  c.lost = std::count_if(first, errors.end(),
                         [&](const PoseError& p) { return p.trans > options.lost_trans; });
  return c;
}

TrajectoryEval EvaluateTrajectory(const core::Trajectory& estimate, const core::Trajectory& truth,
                                  const TrajectoryEvalOptions& options, const SourceNames& names) {
  options.Validate();
  const std::vector<MatchedPair> pairs = MatchOrFail(estimate, truth, options.max_dt, names);
  TrajectoryEval e;
  e.matched = static_cast<long long>(pairs.size());
  e.unmatched = static_cast<long long>(estimate.poses.size()) - e.matched;
  e.align = options.align;
  if (options.align == Alignment::kSe2) e.transform = AlignPairs(estimate, truth, pairs);
  std::vector<double> trans, rot;
  for (const MatchedPair& m : pairs) {
    const core::TimedPose& est = estimate.poses[m.estimate];
    const core::TimedPose& tru = truth.poses[m.truth];
    PoseError p;
    p.t = est.t;
    p.aligned = core::Compose(e.transform, PoseOf(est));
    p.trans = std::hypot(p.aligned.x - tru.x, p.aligned.y - tru.y);
    p.rot = std::fabs(core::NormalizeAngle(p.aligned.theta - tru.theta));
    trans.push_back(p.trans);
    rot.push_back(p.rot);
    e.poses.push_back(p);
  }
  e.ate_trans = Summarize(std::move(trans));
  e.ate_rot = Summarize(std::move(rot));
  e.delta = options.delta;
  RelativeErrors(estimate, truth, pairs, options.delta, &e);
  e.convergence = FindConvergence(e.poses, options);
  return e;
}

core::Pose2 AlignTrajectories(const core::Trajectory& estimate, const core::Trajectory& truth,
                              double max_dt, const SourceNames& names) {
  return AlignPairs(estimate, truth, MatchOrFail(estimate, truth, max_dt, names));
}

core::Stats TrajectoryStats(const TrajectoryEval& e) {
  core::Stats s;
  s.Set("matched", e.matched);
  s.Set("unmatched", e.unmatched);
  s.Set("align", std::string(AlignmentName(e.align)));
  s.Set("ate_rmse", e.ate_trans.rmse);
  s.Set("ate_mean", e.ate_trans.mean);
  s.Set("ate_median", e.ate_trans.median);
  s.Set("ate_max", e.ate_trans.max);
  s.Set("ate_rot_rmse_deg", e.ate_rot.rmse * kDeg);
  s.Set("ate_rot_max_deg", e.ate_rot.max * kDeg);
  s.Set("rpe_delta", static_cast<long long>(e.delta));
  s.Set("rpe_pairs", e.rpe_trans.count);
  s.Set("rpe_trans_rmse", e.rpe_trans.rmse);
  s.Set("rpe_trans_median", e.rpe_trans.median);
  s.Set("rpe_trans_max", e.rpe_trans.max);
  s.Set("rpe_rot_rmse_deg", e.rpe_rot.rmse * kDeg);
  s.Set("rpe_rot_max_deg", e.rpe_rot.max * kDeg);
  const Convergence& c = e.convergence;
  if (c.converged) {
    s.Set("converged_t", c.t);
    s.Set("converged_index", static_cast<long long>(c.index));
  } else {
    s.Set("converged_t", std::string("never"));
    s.Set("converged_index", std::string("never"));
  }
  s.Set("lost", c.lost);
  s.Set("align_x", e.transform.x);
  s.Set("align_y", e.transform.y);
  s.Set("align_theta", e.transform.theta);
  return s;
}

}  // namespace autonav::eval
