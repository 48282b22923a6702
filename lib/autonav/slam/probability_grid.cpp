// SPDX-License-Identifier: MIT
#include "autonav/slam/probability_grid.h"

#include <algorithm>
#include <cmath>

namespace autonav::slam {

uint16_t ProbabilityToValue(float p) {
  p = std::clamp(p, kMinProbability, kMaxProbability);
  float scaled = (p - kMinProbability) / (kMaxProbability - kMinProbability) * (kMaxValue - 1);
  return static_cast<uint16_t>(std::lround(scaled) + 1);
}

std::vector<uint16_t> ComputeUpdateTable(float odds) {
  std::vector<uint16_t> table(kMaxValue + 1);
  table[kUnknownValue] = ProbabilityToValue(ProbabilityFromOdds(odds)) | kUpdateMarker;
  for (uint16_t v = 1; v <= kMaxValue; ++v) {
    float p = ProbabilityFromOdds(Odds(ValueToProbability(v)) * odds);
    table[v] = ProbabilityToValue(p) | kUpdateMarker;
  }
  return table;
}

ProbabilityGrid::ProbabilityGrid(double resolution, core::Vec2 center, int initial_cells)
    : resolution_(resolution),
      origin_{center.x - initial_cells / 2 * resolution, center.y - initial_cells / 2 * resolution},
      width_(initial_cells),
      height_(initial_cells),
      cells_(static_cast<size_t>(initial_cells) * initial_cells, kUnknownValue) {}

ProbabilityGrid ProbabilityGrid::Box(double resolution, core::Vec2 origin, int width, int height) {
  ProbabilityGrid grid(resolution, origin, 1);
  grid.origin_ = origin;
  grid.width_ = std::max(1, width);
  grid.height_ = std::max(1, height);
  grid.cells_.assign(static_cast<size_t>(grid.width_) * grid.height_, kUnknownValue);
  return grid;
}

void ProbabilityGrid::GrowToInclude(core::Vec2 p) {
  int i, j;
  CellOf(p, &i, &j);
  if (InBounds(i, j)) return;
  // Grow by whole multiples of the current size on the side that needs it, so the old cells keep
  // their exact world positions.
  int grow_left = 0, grow_down = 0, new_width = width_, new_height = height_;
  while (i + grow_left < 0 || i + grow_left >= new_width) {
    if (i + grow_left < 0) grow_left += new_width;
    new_width *= 2;
  }
  while (j + grow_down < 0 || j + grow_down >= new_height) {
    if (j + grow_down < 0) grow_down += new_height;
    new_height *= 2;
  }
  std::vector<uint16_t> cells(static_cast<size_t>(new_width) * new_height, kUnknownValue);
  for (int row = 0; row < height_; ++row) {
    std::copy_n(cells_.begin() + static_cast<std::ptrdiff_t>(Index(0, row)), width_,
                cells.begin() + static_cast<std::ptrdiff_t>(
                                    static_cast<size_t>(row + grow_down) * new_width + grow_left));
  }
  for (size_t& k : updated_) {
    size_t row = k / width_, col = k % width_;
    k = (row + grow_down) * new_width + col + grow_left;
  }
  cells_ = std::move(cells);
  origin_ = {origin_.x - grow_left * resolution_, origin_.y - grow_down * resolution_};
  width_ = new_width;
  height_ = new_height;
}

bool ProbabilityGrid::ApplyTable(int i, int j, const std::vector<uint16_t>& table) {
  size_t k = Index(i, j);
  if (cells_[k] & kUpdateMarker) return false;
  uint16_t before = cells_[k];
  cells_[k] = table[before];
  updated_.push_back(k);
  return (cells_[k] & ~kUpdateMarker) != before;
}

void ProbabilityGrid::FinishUpdate() {
  for (size_t k : updated_) cells_[k] &= static_cast<uint16_t>(~kUpdateMarker);
  updated_.clear();
}

void ProbabilityGrid::KnownBounds(int* i0, int* j0, int* i1, int* j1) const {
  *i0 = width_, *j0 = height_, *i1 = 0, *j1 = 0;
  for (int j = 0; j < height_; ++j) {
    for (int i = 0; i < width_; ++i) {
      if (cells_[Index(i, j)] == kUnknownValue) continue;
      *i0 = std::min(*i0, i), *i1 = std::max(*i1, i + 1);
      *j0 = std::min(*j0, j), *j1 = std::max(*j1, j + 1);
    }
  }
  if (*i1 <= *i0) *i0 = *j0 = *i1 = *j1 = 0;
}

void ProbabilityGrid::CropToKnown() {
  FinishUpdate();
  int i0, j0, i1, j1;
  KnownBounds(&i0, &j0, &i1, &j1);
  const int w = std::max(1, i1 - i0), h = std::max(1, j1 - j0);
  std::vector<uint16_t> cells(static_cast<size_t>(w) * h, kUnknownValue);
  for (int j = 0; j < j1 - j0; ++j)
    std::copy_n(cells_.begin() + static_cast<std::ptrdiff_t>(Index(i0, j0 + j)), i1 - i0,
                cells.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(j) * w));
  cells_ = std::move(cells);
  std::vector<size_t>().swap(updated_);  // a finished grid takes no more updates
  origin_ = {origin_.x + i0 * resolution_, origin_.y + j0 * resolution_};
  width_ = w;
  height_ = h;
}

std::vector<core::Vec2> PointsOnKnownCells(const ProbabilityGrid& grid,
                                           const std::vector<core::Vec2>& points,
                                           const core::Pose2& pose) {
  std::vector<core::Vec2> known;
  for (const core::Vec2& p : points) {
    int i, j;
    grid.CellOf(pose.Apply(p), &i, &j);
    if (grid.IsKnown(i, j)) known.push_back(p);
  }
  return known;
}

}  // namespace autonav::slam
