// SPDX-License-Identifier: MIT
#include "autonav/slam/branch_and_bound_matcher.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>

namespace autonav::slam {
namespace {

uint8_t ToByte(float p) { return static_cast<uint8_t>(std::lround(p * 255)); }

// Sliding-window maximum of `in` (length n) over [k, k + w), for k = -(w-1) .. n-1.
void WindowMax(const uint8_t* in, int n, int w, int stride_in, uint8_t* out, int stride_out) {
  std::deque<int> window;  // indices with decreasing values
  for (int k = -(w - 1), last = 0; k < n; ++k) {
    for (; last < std::min(n, k + w); ++last) {
      while (!window.empty() && in[window.back() * stride_in] <= in[last * stride_in])
        window.pop_back();
      window.push_back(last);
    }
    while (!window.empty() && window.front() < k) window.pop_front();
    out[(k + w - 1) * stride_out] = window.empty() ? 0 : in[window.front() * stride_in];
  }
}

// The rotated scans of the search: one per angular step, with each point's base-grid cell.
struct DiscreteScan {
  double angle = 0;  // offset from the initial heading
  std::vector<int> i, j;
  // With a pyramid (Index): each point's index into a level's data(), and the box of stored
  // columns and rows the points fall in, so that a candidate wholly inside the stored box is
  // scored without a bounds test per point (this loop is most of the SLAM's run time).
  std::vector<int> index, column, row;
  int column_min = 0, column_max = 0, row_min = 0, row_max = 0;

  void Index(const PrecomputationGrid& layout) {
    index.resize(i.size());
    column.resize(i.size());
    row.resize(i.size());
    column_min = row_min = std::numeric_limits<int>::max();
    column_max = row_max = std::numeric_limits<int>::min();
    for (size_t k = 0; k < i.size(); ++k) {
      const int c = layout.Column(i[k]), r = layout.Row(j[k]);
      column_min = std::min(column_min, c), column_max = std::max(column_max, c);
      row_min = std::min(row_min, r), row_max = std::max(row_max, r);
      index[k] = r * layout.width() + c;
      column[k] = c;
      row[k] = r;
    }
  }
};

std::vector<DiscreteScan> DiscretizeScans(const ProbabilityGrid& grid,
                                          const std::vector<core::Vec2>& points,
                                          const core::Pose2& initial,
                                          const BranchAndBoundOptions& options) {
  const double step = AngularSearchStep(points, grid.resolution(), options.min_angular_step);
  const int angles = static_cast<int>(std::ceil(options.angular_window / step));
  std::vector<DiscreteScan> scans;
  for (int a = -angles; a <= angles; ++a) {
    DiscreteScan scan;
    scan.angle = a * step;
    const core::Pose2 pose{initial.x, initial.y, initial.theta + scan.angle};
    for (const core::Vec2& p : points) {
      int i, j;
      grid.CellOf(pose.Apply(p), &i, &j);
      scan.i.push_back(i);
      scan.j.push_back(j);
    }
    scans.push_back(std::move(scan));
  }
  return scans;
}

struct Candidate {
  int scan;    // index into the discrete scans
  int dx, dy;  // cell offset of the candidate's lower corner
  double score;
};

template <typename At>
double Score(const DiscreteScan& scan, int dx, int dy, At&& at) {
  long sum = 0;
  for (size_t k = 0; k < scan.i.size(); ++k) sum += at(scan.i[k] + dx, scan.j[k] + dy);
  return static_cast<double>(sum) / (255.0 * static_cast<double>(scan.i.size()));
}

// The same score on one pyramid level, from the scan's precomputed indices.
double Score(const DiscreteScan& scan, int dx, int dy, const PrecomputationGrid& level) {
  const uint8_t* cells = level.data();
  long sum = 0;
  const bool inside = scan.column_min + dx >= 0 && scan.row_min + dy >= 0 &&
                      scan.column_max + dx < level.width() && scan.row_max + dy < level.height();
  if (level.shift() > 0) {
    const int sh = level.shift(), sw = level.stored_width();
    const auto width = static_cast<unsigned>(level.width());
    const auto height = static_cast<unsigned>(level.height());
    for (size_t k = 0; k < scan.column.size(); ++k) {
      const int c = scan.column[k] + dx, r = scan.row[k] + dy;
      if (inside || (static_cast<unsigned>(c) < width && static_cast<unsigned>(r) < height))
        sum += cells[(r >> sh) * sw + (c >> sh)];
    }
    return static_cast<double>(sum) / (255.0 * static_cast<double>(scan.column.size()));
  }
  const int shift = dy * level.width() + dx;
  if (inside) {
    for (int index : scan.index) sum += cells[index + shift];
  } else {
    // Partly outside the stored box (common: the loop-closure window is wider than a submap).
    const auto width = static_cast<unsigned>(level.width());
    const auto height = static_cast<unsigned>(level.height());
    for (size_t k = 0; k < scan.index.size(); ++k)
      if (static_cast<unsigned>(scan.column[k] + dx) < width &&
          static_cast<unsigned>(scan.row[k] + dy) < height)
        sum += cells[scan.index[k] + shift];
  }
  return static_cast<double>(sum) / (255.0 * static_cast<double>(scan.index.size()));
}

bool Better(const Candidate& a, const Candidate& b) {
  if (a.score != b.score) return a.score > b.score;
  if (a.scan != b.scan) return a.scan < b.scan;  // ties: a fixed order, for determinism
  return a.dx != b.dx ? a.dx < b.dx : a.dy < b.dy;
}

ScanMatch ToMatch(const ProbabilityGrid& grid, const core::Pose2& initial,
                  const std::vector<DiscreteScan>& scans, int cells, const Candidate& c) {
  return {{initial.x + c.dx * grid.resolution(), initial.y + c.dy * grid.resolution(),
           core::NormalizeAngle(initial.theta + scans[c.scan].angle)},
          c.score,
          std::abs(c.dx) == cells || std::abs(c.dy) == cells || c.scan == 0 ||
              c.scan + 1 == static_cast<int>(scans.size())};
}

struct Search {
  const PrecomputationStack& stack;
  const std::vector<DiscreteScan>& scans;
  int cells;  // the linear window in cells
  double best_score;
  std::optional<Candidate> best;

  // Candidates [begin, end) at `depth`, sorted best first.
  void Branch(const Candidate* begin, const Candidate* end, int depth) {
    for (const Candidate* c = begin; c != end; ++c) {
      if (c->score <= best_score) return;  // sorted: nothing later can beat the best
      if (depth == 0) {
        best_score = c->score;
        best = *c;
        continue;
      }
      const int half = 1 << (depth - 1);
      const PrecomputationGrid& level = stack.levels[depth - 1];
      std::array<Candidate, 4> children;
      int count = 0;
      for (int ox : {0, half}) {
        for (int oy : {0, half}) {
          int dx = c->dx + ox, dy = c->dy + oy;
          if (dx > cells || dy > cells) continue;
          children[count++] = {c->scan, dx, dy, Score(scans[c->scan], dx, dy, level)};
        }
      }
      // Insertion sort: std::sort on four elements trips GCC's -Warray-bounds.
      for (int a = 1; a < count; ++a)
        for (int b = a; b > 0 && Better(children[b], children[b - 1]); --b)
          std::swap(children[b], children[b - 1]);
      Branch(children.data(), children.data() + count, depth - 1);
    }
  }
};

}  // namespace

PrecomputationGrid::PrecomputationGrid(const ProbabilityGrid& grid, int depth, int pad, int shift)
    : shift_(shift) {
  const int w = 1 << depth;
  int i1, j1;
  grid.KnownBounds(&i0_, &j0_, &i1, &j1);
  const int known_width = i1 - i0_, known_height = j1 - j0_;
  pad_ = std::max(pad, w - 1);
  width_ = known_width + pad_;
  height_ = known_height + pad_;
  // The window maximum for base offset k ∈ [−(w − 1), n) is stored at k + pad_.
  const int skip = pad_ - (w - 1);
  std::vector<uint8_t> base(static_cast<size_t>(known_width) * known_height);
  for (int j = 0; j < known_height; ++j)
    for (int i = 0; i < known_width; ++i)
      base[static_cast<size_t>(j) * known_width + i] =
          grid.IsKnown(i + i0_, j + j0_) ? ToByte(grid.Probability(i + i0_, j + j0_)) : 0;
  // Rows first, then columns: the max over a w × w box.
  std::vector<uint8_t> rows(static_cast<size_t>(width_) * known_height, 0);
  for (int j = 0; j < known_height; ++j)
    WindowMax(&base[static_cast<size_t>(j) * known_width], known_width, w, 1,
              &rows[static_cast<size_t>(j) * width_ + skip], 1);
  cells_.assign(static_cast<size_t>(width_) * height_, 0);
  for (int i = 0; i < width_; ++i)
    WindowMax(&rows[i], known_height, w, width_, &cells_[static_cast<size_t>(skip) * width_ + i],
              width_);
  stored_width_ = width_;
  if (shift_ == 0) return;
  // One value per block: the maximum over its positions.
  const int b = 1 << shift_;
  stored_width_ = (width_ + b - 1) / b;
  const int stored_height = (height_ + b - 1) / b;
  std::vector<uint8_t> blocks(static_cast<size_t>(stored_width_) * stored_height, 0);
  for (int j = 0; j < height_; ++j) {
    uint8_t* row = &blocks[static_cast<size_t>(j >> shift_) * stored_width_];
    const uint8_t* in = &cells_[static_cast<size_t>(j) * width_];
    for (int i = 0; i < width_; ++i) row[i >> shift_] = std::max(row[i >> shift_], in[i]);
  }
  cells_ = std::move(blocks);
}

PrecomputationStack::PrecomputationStack(const ProbabilityGrid& grid, int max_depth) {
  const int pad = max_depth > 0 ? (1 << (max_depth - 1)) - 1 : 0;
  for (int d = 0; d < max_depth; ++d) levels.emplace_back(grid, d, pad, std::max(0, d - 4));
}

size_t PrecomputationStack::bytes() const {
  size_t total = 0;
  for (const PrecomputationGrid& level : levels) total += level.bytes();
  return total;
}

std::optional<ScanMatch> MatchBranchAndBound(const ProbabilityGrid& grid,
                                             const PrecomputationStack& stack,
                                             const std::vector<core::Vec2>& points,
                                             const core::Pose2& initial, double min_score,
                                             const BranchAndBoundOptions& options) {
  if (points.empty() || stack.levels.empty()) return std::nullopt;
  std::vector<DiscreteScan> scans = DiscretizeScans(grid, points, initial, options);
  for (DiscreteScan& scan : scans) scan.Index(stack.levels[0]);
  const int cells = static_cast<int>(std::ceil(options.linear_window / grid.resolution()));
  // The top level's blocks about as wide as the window's half: a deeper top level bounds every
  // candidate by nearly the same maximum and prunes nothing more.
  const int sized = static_cast<int>(std::ceil(std::log2(std::max(1, cells)))) + 1;
  const int depth =
      std::min({static_cast<int>(stack.levels.size()), std::max(1, options.depth), sized}) - 1;
  const int w = 1 << depth;
  const PrecomputationGrid& top = stack.levels[depth];
  std::vector<Candidate> candidates;
  for (int s = 0; s < static_cast<int>(scans.size()); ++s)
    for (int dx = -cells; dx <= cells; dx += w)
      for (int dy = -cells; dy <= cells; dy += w)
        candidates.push_back({s, dx, dy, Score(scans[s], dx, dy, top)});
  std::sort(candidates.begin(), candidates.end(), Better);
  Search search{stack, scans, cells, min_score - 1e-12, std::nullopt};
  search.Branch(candidates.data(), candidates.data() + candidates.size(), depth);
  if (!search.best) return std::nullopt;
  return ToMatch(grid, initial, scans, cells, *search.best);
}

std::optional<ScanMatch> MatchBruteForce(const ProbabilityGrid& grid,
                                         const std::vector<core::Vec2>& points,
                                         const core::Pose2& initial, double min_score,
                                         const BranchAndBoundOptions& options) {
  if (points.empty()) return std::nullopt;
  const std::vector<DiscreteScan> scans = DiscretizeScans(grid, points, initial, options);
  const int cells = static_cast<int>(std::ceil(options.linear_window / grid.resolution()));
  std::optional<Candidate> best;
  double best_score = min_score - 1e-12;
  auto at = [&](int i, int j) {
    return grid.IsKnown(i, j) ? ToByte(grid.Probability(i, j)) : uint8_t{0};
  };
  for (int s = 0; s < static_cast<int>(scans.size()); ++s) {
    for (int dx = -cells; dx <= cells; ++dx) {
      for (int dy = -cells; dy <= cells; ++dy) {
        double score = Score(scans[s], dx, dy, at);
        if (score > best_score) best_score = score, best = Candidate{s, dx, dy, score};
      }
    }
  }
  if (!best) return std::nullopt;
  return ToMatch(grid, initial, scans, cells, *best);
}

}  // namespace autonav::slam
