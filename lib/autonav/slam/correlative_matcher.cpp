// SPDX-License-Identifier: MIT
#include "autonav/slam/correlative_matcher.h"

#include <algorithm>
#include <cmath>
#include <tuple>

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

namespace {

// A candidate of the field search: offsets from the prior in cells of its level and angular steps.
struct FieldCandidate {
  int dx, dy, a;
  double weighted, score;
};

// Scores every translation (dx, dy) in [x0, x1] × [y0, y1] at angle step a (all in cells and steps
// of `level_res` and `step`) and passes each to `take`.
template <typename Value, typename CellOf, typename Take>
void ScoreBlock(const std::vector<core::Vec2>& points, const core::Pose2& prior, double level_res,
                double fine_res, double step, int a, int x0, int x1, int y0, int y1,
                const CorrelativeOptions& options, Value&& value, CellOf&& cell_of, Take&& take,
                std::vector<int>* ci, std::vector<int>* cj) {
  const double da = a * step;
  const core::Pose2 rotated{prior.x, prior.y, prior.theta + da};
  for (size_t k = 0; k < points.size(); ++k)
    cell_of(rotated.Apply(points[k]), &(*ci)[k], &(*cj)[k]);
  const double rotation_penalty = da * da * options.rotation_cost;
  const double scale = 1.0 / (255.0 * static_cast<double>(points.size()));
  for (int dy = y0; dy <= y1; ++dy) {
    for (int dx = x0; dx <= x1; ++dx) {
      long sum = 0;
      for (size_t k = 0; k < points.size(); ++k) sum += value((*ci)[k] + dx, (*cj)[k] + dy);
      const double score = static_cast<double>(sum) * scale;
      const double d2 = (dx * dx + dy * dy) * level_res * level_res;
      take(FieldCandidate{
          dx, dy, a, score * std::exp(-(d2 * options.translation_cost + rotation_penalty)), score});
    }
  }
  (void)fine_res;
}

}  // namespace

ScanMatch MatchField(const LikelihoodField& field, const std::vector<core::Vec2>& points,
                     const core::Pose2& prior, const CorrelativeOptions& options,
                     int coarse_candidates) {
  ScanMatch best{prior, 0};
  if (points.empty()) return best;
  const double res = field.resolution();
  const int f = field.coarse_factor();
  const double step = AngularSearchStep(points, res, options.min_angular_step);
  const int angles = static_cast<int>(std::ceil(options.angular_window / step));
  const int cells = static_cast<int>(std::ceil(options.linear_window / res));
  std::vector<int> ci(points.size()), cj(points.size());
  auto fine_value = [&](int i, int j) { return field.Value(i, j); };
  auto fine_cell = [&](core::Vec2 p, int* i, int* j) { field.CellOf(p, i, j); };
  // Fine blocks around the chosen centres (fine cells and steps), or the whole window.
  std::vector<FieldCandidate> centres;
  int reach_t = cells, reach_a = angles;
  if (coarse_candidates > 0 && f > 1 && (cells > f || angles > f)) {
    // The coarse pass: whole coarse cells and f-fold angular steps over the window.
    const int coarse_cells = (cells + f - 1) / f, coarse_angles = (angles + f - 1) / f;
    std::vector<FieldCandidate> coarse;
    auto coarse_value = [&](int i, int j) { return field.CoarseValue(i, j); };
    auto coarse_cell = [&](core::Vec2 p, int* i, int* j) { field.CoarseCellOf(p, i, j); };
    for (int a = -coarse_angles; a <= coarse_angles; ++a)
      ScoreBlock(
          points, prior, res * f, res, step * f, a, -coarse_cells, coarse_cells, -coarse_cells,
          coarse_cells, options, coarse_value, coarse_cell,
          [&](const FieldCandidate& c) { coarse.push_back(c); }, &ci, &cj);
    std::sort(coarse.begin(), coarse.end(), [](const FieldCandidate& x, const FieldCandidate& y) {
      if (x.weighted != y.weighted) return x.weighted > y.weighted;
      return std::tie(x.a, x.dx, x.dy) < std::tie(y.a, y.dx, y.dy);  // a fixed order on ties
    });
    // The best ones at least two coarse steps apart in translation or angle from each other.
    for (const FieldCandidate& c : coarse) {
      if (static_cast<int>(centres.size()) >= coarse_candidates) break;
      bool near = false;
      for (const FieldCandidate& o : centres)
        near = near || (std::abs(o.dx - c.dx * f) < 2 * f && std::abs(o.dy - c.dy * f) < 2 * f &&
                        std::abs(o.a - c.a * f) < 2 * f);
      if (!near) centres.push_back({c.dx * f, c.dy * f, c.a * f, c.weighted, c.score});
    }
    reach_t = reach_a = f;
  } else {
    centres.push_back({0, 0, 0, 0, 0});
  }
  double best_weighted = -1;
  FieldCandidate winner{0, 0, 0, 0, 0};
  for (const FieldCandidate& centre : centres) {
    const int a0 = std::max(-angles, centre.a - reach_a), a1 = std::min(angles, centre.a + reach_a);
    const int x0 = std::max(-cells, centre.dx - reach_t), x1 = std::min(cells, centre.dx + reach_t);
    const int y0 = std::max(-cells, centre.dy - reach_t), y1 = std::min(cells, centre.dy + reach_t);
    for (int a = a0; a <= a1; ++a)
      ScoreBlock(
          points, prior, res, res, step, a, x0, x1, y0, y1, options, fine_value, fine_cell,
          [&](const FieldCandidate& c) {
            if (c.weighted > best_weighted) best_weighted = c.weighted, winner = c;
          },
          &ci, &cj);
  }
  best.pose = {prior.x + winner.dx * res, prior.y + winner.dy * res,
               core::NormalizeAngle(prior.theta + winner.a * step)};
  best.score = winner.score;
  best.at_window_edge =
      std::abs(winner.dx) == cells || std::abs(winner.dy) == cells || std::abs(winner.a) == angles;
  return best;
}

}  // namespace autonav::slam
