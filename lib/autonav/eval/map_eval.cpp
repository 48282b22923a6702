// SPDX-License-Identifier: MIT
#include "autonav/eval/map_eval.h"

#include <cmath>
#include <vector>

#include "autonav/core/error.h"

namespace autonav::eval {
namespace {

using grid::Cell;

// A rigid transform with its sine and cosine computed once, for millions of cell centres.
struct Transform {
  explicit Transform(const core::Pose2& p)
      : x(p.x), y(p.y), c(std::cos(p.theta)), s(std::sin(p.theta)) {}
  core::Vec2 Apply(core::Vec2 q) const { return {x + c * q.x - s * q.y, y + s * q.x + c * q.y}; }
  double x, y, c, s;
};

// What the truth cells falling in one estimate cell hold.
struct Tally {
  bool occupied = false;
  bool unknown = false;
  bool any = false;
};

// true where a cell of `mask` (width w, height h, row-major from the bottom) lies within
// Chebyshev distance r; the square window is separable, so rows then columns.
std::vector<char> Dilate(const std::vector<char>& mask, int w, int h, int r) {
  std::vector<char> rows(mask.size(), 0), out(mask.size(), 0);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      for (int d = std::max(0, i - r); d <= std::min(w - 1, i + r) && !rows[j * w + i]; ++d) {
        rows[j * w + i] = mask[j * w + d];
      }
    }
  }
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      for (int d = std::max(0, j - r); d <= std::min(h - 1, j + r) && !out[j * w + i]; ++d) {
        out[j * w + i] = rows[d * w + i];
      }
    }
  }
  return out;
}

std::vector<char> Mask(const grid::Map& m, Cell c) {
  std::vector<char> mask(m.cells().size());
  for (size_t k = 0; k < mask.size(); ++k) mask[k] = m.cells()[k] == c;
  return mask;
}

// A truly occupied cell with a truly free 4-neighbour that the estimate knows.
bool SeenSurface(const grid::Map& labels, const grid::Map& estimate, int i, int j) {
  if (labels.at(i, j) != Cell::kOccupied) return false;
  static constexpr int kDi[4] = {1, -1, 0, 0}, kDj[4] = {0, 0, 1, -1};
  for (int n = 0; n < 4; ++n) {
    int a = i + kDi[n], b = j + kDj[n];
    if (labels.InBounds(a, b) && labels.at(a, b) == Cell::kFree &&
        estimate.at(a, b) != Cell::kUnknown) {
      return true;
    }
  }
  return false;
}

}  // namespace

ResampledTruth ResampleTruth(const grid::Map& estimate, const grid::Map& truth,
                             const core::Pose2& transform) {
  const int w = estimate.width(), h = estimate.height();
  std::vector<Tally> tally(static_cast<size_t>(w) * h);
  const Transform to_estimate(core::Inverse(transform)), to_truth(transform);
  for (int j = 0; j < truth.height(); ++j) {
    for (int i = 0; i < truth.width(); ++i) {
      int a, b;
      estimate.WorldToCell(to_estimate.Apply(truth.CellCenter(i, j)), &a, &b);
      if (!estimate.InBounds(a, b)) continue;
      Tally& t = tally[static_cast<size_t>(b) * w + a];
      t.any = true;
      t.occupied |= truth.at(i, j) == Cell::kOccupied;
      t.unknown |= truth.at(i, j) == Cell::kUnknown;
    }
  }
  ResampledTruth r{grid::Map(w, h, estimate.resolution(), estimate.origin(), Cell::kUnknown), 0};
  for (int b = 0; b < h; ++b) {
    for (int a = 0; a < w; ++a) {
      const Tally& t = tally[static_cast<size_t>(b) * w + a];
      Cell label = Cell::kUnknown;
      if (t.any) {
        label = t.occupied ? Cell::kOccupied : t.unknown ? Cell::kUnknown : Cell::kFree;
      } else {
        int i, j;
        truth.WorldToCell(to_truth.Apply(estimate.CellCenter(a, b)), &i, &j);
        if (!truth.InBounds(i, j)) continue;
        label = truth.at(i, j);
      }
      r.labels.set(a, b, label);
      ++r.covered;
    }
  }
  return r;
}

MapEval EvaluateMap(const grid::Map& estimate, const grid::Map& truth,
                    const MapEvalOptions& options, const SourceNames& names) {
  if (options.tolerance < 0) throw core::UsageError("--tolerance must be >= 0");
  const ResampledTruth truth_grid = ResampleTruth(estimate, truth, options.transform);
  if (truth_grid.covered == 0) {
    throw core::InputError(names.estimate, 0,
                           "the map does not overlap " + names.truth +
                               " at all (after the estimate-to-truth transform)");
  }
  const grid::Map& labels = truth_grid.labels;
  const int w = estimate.width(), h = estimate.height(), r = options.tolerance;
  const std::vector<char> near_truth = Dilate(Mask(labels, Cell::kOccupied), w, h, r);
  const std::vector<char> near_estimate = Dilate(Mask(estimate, Cell::kOccupied), w, h, r);
  MapEval e;
  e.tolerance = r;
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const size_t k = static_cast<size_t>(j) * w + i;
      if (estimate.at(i, j) == Cell::kOccupied) {
        ++e.est_occupied;
        e.est_matched += near_truth[k];
      }
      if (SeenSurface(labels, estimate, i, j)) {
        ++e.truth_surface_seen;
        e.truth_surface_found += near_estimate[k];
      }
    }
  }
  auto ratio = [](long long a, long long b) { return b > 0 ? static_cast<double>(a) / b : 0.0; };
  e.precision = ratio(e.est_matched, e.est_occupied);
  e.recall = ratio(e.truth_surface_found, e.truth_surface_seen);
  const double sum = e.precision + e.recall;
  e.f1 = sum > 0 ? 2 * e.precision * e.recall / sum : 0.0;
  return e;
}

core::Stats MapStats(const MapEval& e) {
  core::Stats s;
  s.Set("precision", e.precision);
  s.Set("recall", e.recall);
  s.Set("f1", e.f1);
  s.Set("est_occupied", e.est_occupied);
  s.Set("est_matched", e.est_matched);
  s.Set("truth_surface_seen", e.truth_surface_seen);
  s.Set("truth_surface_found", e.truth_surface_found);
  s.Set("tolerance", static_cast<long long>(e.tolerance));
  return s;
}

}  // namespace autonav::eval
