// SPDX-License-Identifier: MIT
#include "autonav/slam/self_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "autonav/core/parallel.h"
#include "autonav/slam/correlative_matcher.h"
#include "autonav/slam/likelihood_field.h"
#include "autonav/slam/probability_grid.h"

namespace autonav::slam {
namespace {

constexpr double kResolution = 0.05;
constexpr double kFieldSigma = 0.05;

// The nodes of other passes near node k, nearest first, at most `limit`.
std::vector<int> OtherPasses(const std::vector<core::Pose2>& poses,
                             const std::vector<double>& travel, int k,
                             const SelfCheckOptions& options) {
  std::vector<std::pair<double, int>> near;
  const double r2 = options.radius * options.radius;
  for (int m = 0; m < static_cast<int>(poses.size()); ++m) {
    if (std::abs(travel[m] - travel[k]) < options.revisit_gap) continue;
    const double dx = poses[m].x - poses[k].x, dy = poses[m].y - poses[k].y;
    if (dx * dx + dy * dy <= r2) near.push_back({dx * dx + dy * dy, m});
  }
  std::sort(near.begin(), near.end());
  if (static_cast<int>(near.size()) > options.max_neighbours) near.resize(options.max_neighbours);
  std::vector<int> ids;
  for (const auto& [d2, m] : near) ids.push_back(m);
  return ids;
}

// The field of the echoes of nodes `others` at their poses, those seen from the side a sensor at
// `viewer` sees them from: the far face of a thin wall, seen from the next room, is another
// surface a few centimetres off the near one.
LikelihoodField FieldOf(const std::vector<RangeData>& scans, const std::vector<core::Pose2>& poses,
                        core::Vec2 viewer, const std::vector<int>& others) {
  ProbabilityGrid grid(kResolution, viewer);
  std::vector<core::Vec2> echoes;
  for (int m : others) {
    const RangeData placed = Transform(scans[m], poses[m]);
    for (const core::Vec2& p : placed.returns) {
      if (core::Dot(placed.origin - p, viewer - p) <= 0) continue;
      grid.GrowToInclude(p);
      int i, j;
      grid.CellOf(p, &i, &j);
      grid.SetProbability(i, j, kMaxProbability);
      echoes.push_back(p);
    }
  }
  LikelihoodField field(kFieldSigma);
  field.Update(grid, echoes);
  return field;
}

double Score(const LikelihoodField& field, const std::vector<core::Vec2>& points,
             const core::Pose2& pose) {
  long sum = 0;
  for (const core::Vec2& p : points) {
    int i, j;
    field.CellOf(pose.Apply(p), &i, &j);
    sum += field.Value(i, j);
  }
  return points.empty() ? 0
                        : static_cast<double>(sum) / (255.0 * static_cast<double>(points.size()));
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace

void CompareWithOdometry(const std::vector<double>& times, const std::vector<core::Pose2>& odometry,
                         const std::vector<core::Pose2>& trajectory,
                         const SelfCheckOptions& options, SelfCheck* check) {
  double worst = -1;
  for (size_t k = 1; k < std::min(odometry.size(), trajectory.size()); ++k) {
    const core::Pose2 o = core::Between(odometry[k - 1], odometry[k]);
    const core::Pose2 s = core::Between(trajectory[k - 1], trajectory[k]);
    const double dt = std::hypot(o.x - s.x, o.y - s.y);
    const double dr = std::abs(core::NormalizeAngle(o.theta - s.theta));
    ++check->steps;
    const bool jump = dt > options.jump_translation || dr > options.jump_rotation;
    if (jump) ++check->jumps;
    check->largest_step_translation = std::max(check->largest_step_translation, dt);
    check->largest_step_rotation = std::max(check->largest_step_rotation, dr);
    // The worst step: by how far it exceeds the jump bounds, the larger of the two.
    const double badness = std::max(dt / options.jump_translation, dr / options.jump_rotation);
    if (badness > worst) worst = badness, check->largest_jump_t = times[k];
  }
}

SelfCheck CheckRevisits(const std::vector<RangeData>& scans, const std::vector<core::Pose2>& poses,
                        const std::vector<double>& travel, const SelfCheckOptions& options) {
  SelfCheck check;
  const int n = static_cast<int>(poses.size());
  const int samples = std::min(n, options.samples);
  CorrelativeOptions search;
  search.linear_window = options.window;
  search.angular_window = options.angular_window;
  search.translation_cost = search.rotation_cost = 0;
  // Each place on its own (side by side), then counted in order.
  struct Place {
    bool compared = false;
    double agreement = 1, shift = 0;
  };
  std::vector<Place> places(samples);
  core::ParallelFor(samples, options.threads, [&](size_t s) {
    const int k = static_cast<int>((static_cast<long long>(s) * n) / samples);
    const std::vector<int> others = OtherPasses(poses, travel, k, options);
    if (static_cast<int>(others.size()) < options.min_neighbours) return;
    const LikelihoodField field = FieldOf(scans, poses, poses[k].Apply(scans[k].origin), others);
    const std::vector<core::Vec2> points = AdaptiveVoxelFilter(scans[k].returns, {0.5, 200, 50});
    const ScanMatch best = MatchField(field, points, poses[k], search, 4);
    // A best pose on the window's border is an alias (a maze's next corridor), not a correction.
    if (best.score < options.min_fit || best.at_window_edge) return;
    places[s] = {true, std::min(1.0, Score(field, points, poses[k]) / best.score),
                 std::hypot(best.pose.x - poses[k].x, best.pose.y - poses[k].y)};
  });
  std::vector<double> agreements, shifts;
  check.sampled = samples;
  for (int s = 0; s < samples; ++s) {
    if (!places[s].compared) continue;
    const int k = static_cast<int>((static_cast<long long>(s) * n) / samples);
    ++check.compared;
    agreements.push_back(places[s].agreement);
    shifts.push_back(places[s].shift);
    if (places[s].agreement < options.agreement) ++check.disagreeing;
    if (places[s].agreement < check.worst_agreement)
      check.worst_agreement = places[s].agreement, check.worst = poses[k].position();
  }
  check.agreement_median = agreements.empty() ? 1 : Quantile(agreements, 0.5);
  check.shift_median = Quantile(shifts, 0.5);
  check.shift_p90 = Quantile(shifts, 0.9);
  check.consistent = check.disagreeing <= options.max_disagreeing * check.compared;
  check.doubtful = !check.consistent && check.disagreeing <= options.max_doubtful * check.compared;
  return check;
}

std::string SelfCheck::Verdict() const {
  // Figures for people: a fixed number of decimals, zeros kept.
  auto FormatFixed = [](double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return std::string(buf);
  };
  std::string text = consistent ? "consistent" : doubtful ? "DOUBTFUL" : "INCONSISTENT";
  if (compared == 0) {
    text += ": no place was seen alike on two passes, nothing to compare";
  } else {
    text += ": " + std::to_string(disagreeing) + " of " + std::to_string(compared) +
            " places seen again disagree with their other passes (median fit " +
            FormatFixed(agreement_median, 2) + " of the best, which lies a median " +
            FormatFixed(shift_median, 3) + " m away";
    if (disagreeing > 0)
      text += "; worst " + FormatFixed(worst_agreement, 2) + " at " + FormatFixed(worst.x, 1) +
              "," + FormatFixed(worst.y, 1);
    text += ")";
  }
  text += "; " + std::to_string(unsure_matches) + " of " + std::to_string(matched) +
          " scan matches unsure";
  if (steps == 0) {
    text += "; no odometry to compare";
  } else {
    text += "; " + std::to_string(jumps) + " of " + std::to_string(steps) +
            " steps jump away from the odometry (largest gaps " +
            FormatFixed(largest_step_translation, 2) + " m, " +
            FormatFixed(largest_step_rotation * 180 / std::numbers::pi, 1) + " deg";
    if (jumps > 0) text += "; worst at t=" + FormatFixed(largest_jump_t, 3);
    text += ")";
  }
  return text;
}

void SelfCheck::AddTo(core::Stats* stats) const {
  stats->Set("check_consistent", static_cast<long long>(consistent ? 1 : 0));
  stats->Set("check_verdict", std::string(consistent ? "consistent"
                                          : doubtful ? "doubtful"
                                                     : "inconsistent"));
  stats->Set("check_sampled", static_cast<long long>(sampled));
  stats->Set("check_compared", static_cast<long long>(compared));
  stats->Set("check_disagreeing", static_cast<long long>(disagreeing));
  stats->Set("check_agreement_median", agreement_median);
  stats->Set("check_shift_median", shift_median);
  stats->Set("check_shift_p90", shift_p90);
  stats->Set("check_unsure_matches", unsure_matches);
  stats->Set("check_odometry_steps", steps);
  stats->Set("check_odometry_jumps", jumps);
  stats->Set("check_odometry_largest_gap_m", largest_step_translation);
  stats->Set("check_odometry_largest_gap_rad", largest_step_rotation);
}

}  // namespace autonav::slam
