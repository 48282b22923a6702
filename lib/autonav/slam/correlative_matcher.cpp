// SPDX-License-Identifier: MIT
#include "autonav/slam/correlative_matcher.h"

#include <algorithm>
#include <cmath>

namespace autonav::slam {

double AngularSearchStep(const std::vector<core::Vec2>& points, double resolution,
                         double min_step) {
  double r = 0;
  for (const core::Vec2& p : points) r = std::max(r, std::hypot(p.x, p.y));
  if (r < resolution) return std::max(min_step, 0.1);
  double step = std::acos(std::clamp(1 - resolution * resolution / (2 * r * r), -1.0, 1.0));
  return std::max(step, min_step);
}

namespace {

// The search of MatchCorrelative over any per-cell score in [0, 1] (`value(i, j)`), on the cells of
// `grid`.
template <typename Value>
ScanMatch Search(const ProbabilityGrid& grid, const std::vector<core::Vec2>& points,
                 const core::Pose2& prior, const CorrelativeOptions& options, Value&& value) {
  ScanMatch best{prior, 0};
  if (points.empty()) return best;
  const double res = grid.resolution();
  const double step = AngularSearchStep(points, res, options.min_angular_step);
  const int angles = static_cast<int>(std::ceil(options.angular_window / step));
  const int cells = static_cast<int>(std::ceil(options.linear_window / res));
  const int side = 2 * cells + 1;
  std::vector<double> sums(static_cast<size_t>(side) * side);
  std::vector<int> ci(points.size()), cj(points.size());
  double best_weighted = -1;
  for (int a = -angles; a <= angles; ++a) {
    const double da = a * step;
    const core::Pose2 rotated{prior.x, prior.y, prior.theta + da};
    for (size_t k = 0; k < points.size(); ++k)
      grid.CellOf(rotated.Apply(points[k]), &ci[k], &cj[k]);
    std::fill(sums.begin(), sums.end(), 0.0);
    for (int dy = -cells; dy <= cells; ++dy) {
      for (int dx = -cells; dx <= cells; ++dx) {
        double sum = 0;
        for (size_t k = 0; k < points.size(); ++k) sum += value(ci[k] + dx, cj[k] + dy);
        sums[static_cast<size_t>(dy + cells) * side + dx + cells] = sum;
      }
    }
    const double rotation_penalty = da * da * options.rotation_cost;
    for (int dy = -cells; dy <= cells; ++dy) {
      for (int dx = -cells; dx <= cells; ++dx) {
        double score = sums[static_cast<size_t>(dy + cells) * side + dx + cells] /
                       static_cast<double>(points.size());
        double d2 = (dx * dx + dy * dy) * res * res;
        double weighted = score * std::exp(-(d2 * options.translation_cost + rotation_penalty));
        if (weighted > best_weighted) {
          best_weighted = weighted;
          best = {{prior.x + dx * res, prior.y + dy * res, core::NormalizeAngle(prior.theta + da)},
                  score,
                  std::abs(dx) == cells || std::abs(dy) == cells || std::abs(a) == angles};
        }
      }
    }
  }
  return best;
}

}  // namespace

ScanMatch MatchCorrelative(const ProbabilityGrid& grid, const std::vector<core::Vec2>& points,
                           const core::Pose2& prior, const CorrelativeOptions& options) {
  return Search(grid, points, prior, options,
                [&](int i, int j) { return static_cast<double>(grid.Probability(i, j)); });
}

ScanMatch MatchCorrelative(const ProbabilityGrid& grid, const LikelihoodField& field,
                           const std::vector<core::Vec2>& points, const core::Pose2& prior,
                           const CorrelativeOptions& options) {
  return Search(grid, points, prior, options,
                [&](int i, int j) { return field.Value(i, j) * (1.0 / 255); });
}

}  // namespace autonav::slam
