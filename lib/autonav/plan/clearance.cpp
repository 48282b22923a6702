// SPDX-License-Identifier: MIT
#include "autonav/plan/clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "autonav/core/format.h"
#include "autonav/core/saturate.h"
#include "autonav/plan/segment_cells.h"

namespace autonav::plan {
namespace {

// Ties are settled against the robot: a distance must exceed the radius by this many cells, so
// that an-check, which recomputes every distance in its own floating-point order, agrees.
constexpr double kTieCells = 1e-9;

// Squared distance, in cells, along one axis from a cell centre to a cell square n cells away.
inline float AxisTerm(int n) { return n == 0 ? 0.0f : (n - 0.5f) * (n - 0.5f); }

// Squared distance from segment a-b to the closed rectangle r: 0 when they meet, else the least
// of the end points' distances to r and the corners' distances to the segment (the closest pair
// of two disjoint convex shapes has a vertex of one of them). The same value as
// core::SegmentRectDistance squared, without its square roots.
double SegmentRectDistance2(core::Vec2 a, core::Vec2 b, const core::Rect& r) {
  double t0 = 0, t1 = 1;
  const double p[2] = {a.x, a.y}, d[2] = {b.x - a.x, b.y - a.y};
  const double lo[2] = {r.xmin, r.ymin}, hi[2] = {r.xmax, r.ymax};
  bool meets = true;
  for (int k = 0; k < 2 && meets; ++k) {
    if (d[k] == 0) {
      meets = p[k] >= lo[k] && p[k] <= hi[k];
      continue;
    }
    double u = (lo[k] - p[k]) / d[k], v = (hi[k] - p[k]) / d[k];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
    meets = t0 <= t1;
  }
  if (meets) return 0;
  auto point_rect = [&](core::Vec2 q) {
    double dx = std::max({r.xmin - q.x, 0.0, q.x - r.xmax});
    double dy = std::max({r.ymin - q.y, 0.0, q.y - r.ymax});
    return dx * dx + dy * dy;
  };
  const double ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
  auto corner_segment = [&](double cx, double cy) {
    double t = len2 > 0 ? std::clamp(((cx - a.x) * ex + (cy - a.y) * ey) / len2, 0.0, 1.0) : 0;
    double dx = a.x + t * ex - cx, dy = a.y + t * ey - cy;
    return dx * dx + dy * dy;
  };
  return std::min({point_rect(a), point_rect(b), corner_segment(r.xmin, r.ymin),
                   corner_segment(r.xmax, r.ymin), corner_segment(r.xmax, r.ymax),
                   corner_segment(r.xmin, r.ymax)});
}

double PointRectDistance(core::Vec2 p, const core::Rect& r) {
  double dx = std::max({r.xmin - p.x, 0.0, p.x - r.xmax});
  double dy = std::max({r.ymin - p.y, 0.0, p.y - r.ymax});
  return std::hypot(dx, dy);
}

}  // namespace

Clearance::Clearance(const grid::Map& map, bool unknown_blocks, double cap)
    : map_(map),
      cap_(std::max(cap, 0.0)),
      cap_cells_(core::CeilToInt(cap_ / map.resolution()) + 1),
      blocked_(static_cast<size_t>(map.CellCount())),
      dist2_(static_cast<size_t>(map.CellCount())) {
  const auto& cells = map.cells();
  for (size_t k = 0; k < cells.size(); ++k) {
    blocked_[k] =
        cells[k] == grid::Cell::kOccupied || (unknown_blocks && cells[k] == grid::Cell::kUnknown);
  }
  Compute();
}

void Clearance::Compute() {
  const int w = map_.width(), h = map_.height(), c = cap_cells_;
  // Row pass: column distance to the nearest blocked cell of the same row, capped at c + 1.
  // The nearest blocked columns on either side are kept for the segment tests.
  left_.resize(static_cast<size_t>(w) * h);
  right_.resize(static_cast<size_t>(w) * h);
  std::vector<int> row_dist(static_cast<size_t>(w) * h);
  for (int j = 0; j < h; ++j) {
    const size_t row = static_cast<size_t>(j) * w;
    const uint8_t* b = &blocked_[row];
    int last = -1;
    for (int i = 0; i < w; ++i) left_[row + i] = last = b[i] ? i : last;
    last = w;
    for (int i = w - 1; i >= 0; --i) right_[row + i] = last = b[i] ? i : last;
    for (int i = 0; i < w; ++i) {
      int d = std::min(left_[row + i] < 0 ? c + 1 : i - left_[row + i],
                       right_[row + i] >= w ? c + 1 : right_[row + i] - i);
      row_dist[row + i] = std::min(d, c + 1);
    }
  }
  // Column pass: the nearest square is in some row l within the cap; its distance splits into
  // the row offset and that row's column distance because squares are axis-aligned.
  const float cap2 = static_cast<float>((cap_ / map_.resolution()) * (cap_ / map_.resolution()));
  for (int j = 0; j < h; ++j) {
    const int l0 = std::max(0, j - c), l1 = std::min(h - 1, j + c);
    for (int i = 0; i < w; ++i) {
      float best = std::numeric_limits<float>::infinity();
      for (int l = l0; l <= l1; ++l) {
        best = std::min(
            best, AxisTerm(row_dist[static_cast<size_t>(l) * w + i]) + AxisTerm(std::abs(l - j)));
      }
      dist2_[Index(i, j)] = std::min(best, cap2);
    }
  }
  blocks_x_ = (w + kBlock - 1) / kBlock;
  blocks_y_ = (h + kBlock - 1) / kBlock;
  block_min2_.assign(static_cast<size_t>(blocks_x_) * blocks_y_,
                     std::numeric_limits<float>::infinity());
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      float& m = block_min2_[static_cast<size_t>(j / kBlock) * blocks_x_ + i / kBlock];
      m = std::min(m, blocked_[Index(i, j)] ? 0.0f : dist2_[Index(i, j)]);
    }
  }
}

double Clearance::At(int i, int j) const {
  return std::min(std::sqrt(static_cast<double>(dist2_[Index(i, j)])) * map_.resolution(), cap_);
}

bool Clearance::CentreClear(int i, int j, double r) const {
  if (Blocked(i, j)) return false;
  return std::sqrt(static_cast<double>(dist2_[Index(i, j)])) >= r / map_.resolution() + kTieCells;
}

bool Clearance::PointClear(core::Vec2 p, double r) const { return SegmentClear(p, p, r); }

bool Clearance::SegmentClear(core::Vec2 a, core::Vec2 b, double r) const {
  const double res = map_.resolution();
  const core::Vec2 o = map_.origin();
  // Walk the cells the segment touches. A point of a cell is within half a diagonal of its
  // centre, so the centre distance classifies most cells at once: safe, or surely colliding.
  // Only the rows near the cells in between need the exact row test. Blocks of cells whose
  // every cell is safe are crossed without visiting their cells.
  const double rc = r / res;
  const double safe = rc + std::sqrt(0.5) + 2 * kTieCells;
  const float safe2 = r > 0 ? static_cast<float>(safe * safe) : 0.1f;  // r = 0: no blocked cell
  const double hit = rc - std::sqrt(0.5) - 2 * kTieCells;
  const float hit2 = hit > 0 ? static_cast<float>(hit * hit) : -1.0f;
  const int span = core::CeilToInt(rc) + 1;
  std::vector<std::pair<int, int>> rows;  // row intervals to test exactly, merged as they come
  auto cell = [&](int i, int j) {
    if (!map_.InBounds(i, j)) return true;  // outside the map nothing blocks (an-check)
    if (Blocked(i, j)) return false;
    if (r <= 0) return true;  // touching no blocked cell is the whole test
    const float d2 = dist2_[Index(i, j)];
    if (d2 >= safe2) return true;
    if (d2 < hit2) return false;
    const int lo = j - span, hi = j + span;
    if (!rows.empty() && lo <= rows.back().second + 1 && hi >= rows.back().first - 1) {
      rows.back() = {std::min(lo, rows.back().first), std::max(hi, rows.back().second)};
    } else {
      rows.emplace_back(lo, hi);
    }
    return true;
  };
  const double ax = (a.x - o.x) / res, ay = (a.y - o.y) / res;
  const double bx = (b.x - o.x) / res, by = (b.y - o.y) / res;
  const double k = kBlock;
  bool clear =
      ForEachCellOnSegment(ax / k, ay / k, bx / k, by / k, kTieCells / k, [&](int i, int j) {
        if (i < 0 || j < 0 || i >= blocks_x_ || j >= blocks_y_) return true;
        if (block_min2_[static_cast<size_t>(j) * blocks_x_ + i] >= safe2) return true;
        // The piece of the segment within this block (grown by the tie), cell by cell.
        double t0 = 0, t1 = 1;
        const double p[2] = {ax, ay}, d[2] = {bx - ax, by - ay};
        const double lo[2] = {i * k - 2 * kTieCells, j * k - 2 * kTieCells};
        const double hi[2] = {(i + 1) * k + 2 * kTieCells, (j + 1) * k + 2 * kTieCells};
        for (int m = 0; m < 2; ++m) {
          if (d[m] == 0) {
            if (p[m] < lo[m] || p[m] > hi[m]) return true;
            continue;
          }
          double u = (lo[m] - p[m]) / d[m], v = (hi[m] - p[m]) / d[m];
          if (u > v) std::swap(u, v);
          t0 = std::max(t0, u);
          t1 = std::min(t1, v);
        }
        if (t0 > t1) return true;
        return ForEachCellOnSegment(ax + t0 * d[0], ay + t0 * d[1], ax + t1 * d[0], ay + t1 * d[1],
                                    kTieCells, cell);
      });
  if (!clear) return false;
  for (auto [first, last] : rows) {
    if (!RowsClear(a, b, r, first, last)) return false;
  }
  return true;
}

bool Clearance::RowsClear(core::Vec2 a, core::Vec2 b, double r, int first, int last) const {
  const double res = map_.resolution();
  const core::Vec2 o = map_.origin();
  // Cell units: cell (i, j) is the square [i, i+1] x [j, j+1].
  const double ax = (a.x - o.x) / res, ay = (a.y - o.y) / res;
  const double bx = (b.x - o.x) / res, by = (b.y - o.y) / res;
  const double reach = r / res + kTieCells;  // distances below this collide (cell units)
  const double ylo = std::min(ay, by), yhi = std::max(ay, by);
  const int w = map_.width();
  const int j0 = std::max({0, first, core::FloorToInt(ylo - reach) - 1});
  const int j1 = std::min({map_.height() - 1, last, core::FloorToInt(yhi + reach) + 1});
  const double limit = r + kTieCells * res, limit2 = limit * limit;
  auto collides = [&](int i, int j) {
    return i >= 0 && i < w && SegmentRectDistance2(a, b, map_.CellRect(i, j)) < limit2;
  };
  for (int j = j0; j <= j1; ++j) {
    // The gap between the segment and this row's band bounds every distance in the row.
    if (j - yhi >= reach || ylo - (j + 1) >= reach) continue;
    const int* left = &left_[static_cast<size_t>(j) * w];
    const int* right = &right_[static_cast<size_t>(j) * w];
    // The x-range where the segment lies in the closed band [j, j + 1] (widened by the tie).
    double t0 = 0, t1 = 1;
    if (ay != by) {
      t0 = (j - kTieCells - ay) / (by - ay);
      t1 = (j + 1 + kTieCells - ay) / (by - ay);
      if (t0 > t1) std::swap(t0, t1);
      t0 = std::max(t0, 0.0);
      t1 = std::min(t1, 1.0);
    } else if (ay < j - kTieCells || ay > j + 1 + kTieCells) {
      t0 = 1, t1 = 0;
    }
    int k0, k1;
    if (t0 <= t1) {  // the segment crosses the band: a blocked cell over its x-range touches it
      double xa = ax + t0 * (bx - ax), xb = ax + t1 * (bx - ax);
      if (xa > xb) std::swap(xa, xb);
      k0 = std::clamp(core::FloorToInt(xa - kTieCells), 0, w - 1);
      k1 = std::clamp(core::FloorToInt(xb + kTieCells), 0, w - 1);
      if (xb + kTieCells >= 0 && xa - kTieCells <= w && right[k0] <= k1) return false;
    } else {  // the band lies beyond one end: the nearest point is that end
      double x = (j + 0.5 > yhi) == (ay > by) ? ax : bx;
      k0 = k1 = std::clamp(core::FloorToInt(x), 0, w - 1);
      if (Blocked(k0, j) && collides(k0, j)) return false;
    }
    // Distance to a square of this row is convex in its column, so the nearest blocked cell on
    // each side of the closest columns is the only candidate there.
    if (r > 0 && (collides(left[k0], j) || collides(right[k1], j))) return false;
    if (r <= 0 && t0 > t1 && (collides(left[k0], j) || collides(right[k1], j))) return false;
  }
  return true;
}

std::string Clearance::DescribeNearestBlocked(core::Vec2 p, double r) const {
  int ci, cj;
  map_.WorldToCell(p, &ci, &cj);
  const int w = core::CeilToInt(r / map_.resolution()) + 1;
  double best = std::numeric_limits<double>::infinity();
  int bi = -1, bj = -1;
  for (int j = std::max(0, cj - w); j <= std::min(map_.height() - 1, cj + w); ++j) {
    for (int i = std::max(0, ci - w); i <= std::min(map_.width() - 1, ci + w); ++i) {
      double d = Blocked(i, j) ? PointRectDistance(p, map_.CellRect(i, j)) : best;
      if (d < best) {
        best = d;
        bi = i;
        bj = j;
      }
    }
  }
  if (bi < 0) return "no blocked cell";
  core::Vec2 c = map_.CellCenter(bi, bj);
  return std::string(map_.at(bi, bj) == grid::Cell::kUnknown ? "the unknown" : "the occupied") +
         " cell at (" + core::FormatFixed(c.x) + ", " + core::FormatFixed(c.y) + ")";
}

}  // namespace autonav::plan
