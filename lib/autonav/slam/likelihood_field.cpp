// SPDX-License-Identifier: MIT
#include "autonav/slam/likelihood_field.h"

#include <algorithm>
#include <cmath>

namespace autonav::slam {
namespace {
// A cell counts as a wall once its hits outweigh its misses.
constexpr float kOccupied = 0.5f;
}  // namespace

LikelihoodField::LikelihoodField(double sigma) : sigma_(sigma) {}

void LikelihoodField::Update(const ProbabilityGrid& grid, const std::vector<core::Vec2>& hits) {
  if (grid.width() != width_ || grid.height() != height_ || grid.origin().x != origin_.x ||
      grid.origin().y != origin_.y || grid.resolution() != resolution_) {
    Rebuild(grid);
    return;
  }
  for (const core::Vec2& p : hits) {
    int i, j;
    grid.CellOf(p, &i, &j);
    if (grid.IsKnown(i, j) && grid.Probability(i, j) > kOccupied) Stamp(i, j);
  }
}

void LikelihoodField::Rebuild(const ProbabilityGrid& grid) {
  resolution_ = grid.resolution();
  origin_ = grid.origin();
  width_ = grid.width();
  height_ = grid.height();
  radius_ = static_cast<int>(std::ceil(3 * sigma_ / resolution_));
  const int side = 2 * radius_ + 1;
  kernel_.assign(static_cast<size_t>(side) * side, 0);
  for (int b = -radius_; b <= radius_; ++b)
    for (int a = -radius_; a <= radius_; ++a)
      kernel_[static_cast<size_t>(b + radius_) * side + a + radius_] =
          static_cast<uint8_t>(std::lround(255 * std::exp(-(a * a + b * b) * resolution_ *
                                                          resolution_ / (2 * sigma_ * sigma_))));
  values_.assign(static_cast<size_t>(width_) * height_, 0);
  for (int j = 0; j < height_; ++j)
    for (int i = 0; i < width_; ++i)
      if (grid.IsKnown(i, j) && grid.Probability(i, j) > kOccupied) Stamp(i, j);
}

void LikelihoodField::Stamp(int i, int j) {
  const int side = 2 * radius_ + 1;
  const int b0 = std::max(-radius_, -j), b1 = std::min(radius_, height_ - 1 - j);
  const int a0 = std::max(-radius_, -i), a1 = std::min(radius_, width_ - 1 - i);
  for (int b = b0; b <= b1; ++b) {
    uint8_t* row = &values_[static_cast<size_t>(j + b) * width_ + i];
    const uint8_t* k = &kernel_[static_cast<size_t>(b + radius_) * side + radius_];
    for (int a = a0; a <= a1; ++a) row[a] = std::max(row[a], k[a]);
  }
}

}  // namespace autonav::slam
