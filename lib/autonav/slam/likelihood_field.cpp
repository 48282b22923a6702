// SPDX-License-Identifier: MIT
#include "autonav/slam/likelihood_field.h"

#include <algorithm>
#include <cmath>

namespace autonav::slam {
namespace {
// A cell counts as a wall once its hits outweigh its misses.
constexpr float kOccupied = 0.5f;
}  // namespace

LikelihoodField::LikelihoodField(double sigma, int coarse_factor)
    : sigma_(sigma), coarse_factor_(std::max(1, coarse_factor)) {}

void LikelihoodField::Update(const ProbabilityGrid& grid, const std::vector<core::Vec2>& hits) {
  if (grid.width() != fine_.width || grid.height() != fine_.height ||
      grid.origin().x != fine_.origin.x || grid.origin().y != fine_.origin.y ||
      grid.resolution() != fine_.resolution) {
    Rebuild(grid);
    return;
  }
  for (const core::Vec2& p : hits) {
    int i, j;
    grid.CellOf(p, &i, &j);
    if (grid.IsKnown(i, j) && grid.Probability(i, j) > kOccupied) StampOccupied(i, j);
  }
}

void LikelihoodField::Rebuild(const ProbabilityGrid& grid) {
  const int f = coarse_factor_;
  fine_.Reset(grid.resolution(), grid.origin(), grid.width(), grid.height(), sigma_);
  coarse_.Reset(grid.resolution() * f, grid.origin(), (grid.width() + f - 1) / f,
                (grid.height() + f - 1) / f, grid.resolution() * f);
  for (int j = 0; j < grid.height(); ++j)
    for (int i = 0; i < grid.width(); ++i)
      if (grid.IsKnown(i, j) && grid.Probability(i, j) > kOccupied) StampOccupied(i, j);
}

void LikelihoodField::StampOccupied(int i, int j) {
  fine_.Stamp(i, j);
  coarse_.Stamp(i / coarse_factor_, j / coarse_factor_);
}

void LikelihoodField::Level::Reset(double res, core::Vec2 corner, int w, int h, double sigma) {
  resolution = res;
  origin = corner;
  width = w;
  height = h;
  radius = static_cast<int>(std::ceil(3 * sigma / res));
  const int side = 2 * radius + 1;
  kernel.assign(static_cast<size_t>(side) * side, 0);
  for (int b = -radius; b <= radius; ++b)
    for (int a = -radius; a <= radius; ++a)
      kernel[static_cast<size_t>(b + radius) * side + a + radius] = static_cast<uint8_t>(
          std::lround(255 * std::exp(-(a * a + b * b) * res * res / (2 * sigma * sigma))));
  values.assign(static_cast<size_t>(width) * height, 0);
}

void LikelihoodField::Level::Stamp(int i, int j) {
  const int side = 2 * radius + 1;
  const int b0 = std::max(-radius, -j), b1 = std::min(radius, height - 1 - j);
  const int a0 = std::max(-radius, -i), a1 = std::min(radius, width - 1 - i);
  for (int b = b0; b <= b1; ++b) {
    uint8_t* row = &values[static_cast<size_t>(j + b) * width + i];
    const uint8_t* k = &kernel[static_cast<size_t>(b + radius) * side + radius];
    for (int a = a0; a <= a1; ++a) row[a] = std::max(row[a], k[a]);
  }
}

}  // namespace autonav::slam
