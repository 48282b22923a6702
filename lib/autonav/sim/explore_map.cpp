// SPDX-License-Identifier: MIT
#include "autonav/sim/explore_map.h"
#include "autonav/core/saturate.h"

#include <algorithm>
#include <cmath>

namespace autonav::sim {
namespace {

constexpr uint8_t kReachable = 1;
constexpr uint8_t kSeen = 2;

}  // namespace

ExploreMap::ExploreMap(const grid::Map& world, core::Vec2 start, double belief_resolution)
    : world_(world),
      state_(static_cast<size_t>(world.CellCount()), 0),
      factor_(std::max(1, core::RoundToInt(belief_resolution / world.resolution()))),
      belief_((world.width() + factor_ - 1) / factor_, (world.height() + factor_ - 1) / factor_,
              world.resolution() * factor_, world.origin(), grid::Cell::kUnknown) {
  FloodReachable(start);
}

void ExploreMap::FloodReachable(core::Vec2 start) {
  int si, sj;
  world_.WorldToCell(start, &si, &sj);
  if (!world_.InBounds(si, sj) || world_.at(si, sj) != grid::Cell::kFree) return;
  const int w = world_.width(), h = world_.height();
  std::vector<int> stack{sj * w + si};
  state_[static_cast<size_t>(sj) * w + si] = kReachable;
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    ++reachable_;
    const int i = k % w, j = k / w;
    const int next[4][2] = {{i + 1, j}, {i - 1, j}, {i, j + 1}, {i, j - 1}};
    for (const auto& n : next) {
      if (n[0] < 0 || n[1] < 0 || n[0] >= w || n[1] >= h) continue;
      const size_t m = static_cast<size_t>(n[1]) * w + n[0];
      if (state_[m] != 0 || world_.at(n[0], n[1]) != grid::Cell::kFree) continue;
      state_[m] = kReachable;
      stack.push_back(static_cast<int>(m));
    }
  }
}

void ExploreMap::Seen(int i, int j) {
  uint8_t& s = state_[static_cast<size_t>(j) * world_.width() + i];
  if (!(s & kSeen)) {
    s |= kSeen;
    seen_reachable_ += s & kReachable;
  }
  const int bi = i / factor_, bj = j / factor_;
  if (belief_.at(bi, bj) == grid::Cell::kUnknown) belief_.set(bi, bj, grid::Cell::kFree);
}

void ExploreMap::Hit(int i, int j) { belief_.set(i / factor_, j / factor_, grid::Cell::kOccupied); }

void ExploreMap::MarkFootprint(core::Vec2 p, double radius) {
  const double res = belief_.resolution();
  const core::Vec2 o = belief_.origin();
  const int i0 = core::FloorToInt((p.x - radius - o.x) / res);
  const int i1 = core::FloorToInt((p.x + radius - o.x) / res);
  const int j0 = core::FloorToInt((p.y - radius - o.y) / res);
  const int j1 = core::FloorToInt((p.y + radius - o.y) / res);
  for (int j = std::max(0, j0); j <= std::min(belief_.height() - 1, j1); ++j) {
    for (int i = std::max(0, i0); i <= std::min(belief_.width() - 1, i1); ++i) {
      // Only blocks wholly inside the disc: the robot's body says nothing about its surroundings.
      const core::Rect r = belief_.CellRect(i, j);
      const double fx = std::max(std::abs(r.xmin - p.x), std::abs(r.xmax - p.x));
      const double fy = std::max(std::abs(r.ymin - p.y), std::abs(r.ymax - p.y));
      if (std::hypot(fx, fy) <= radius && belief_.at(i, j) == grid::Cell::kUnknown) {
        belief_.set(i, j, grid::Cell::kFree);
      }
    }
  }
}

double ExploreMap::reachable_area() const {
  return static_cast<double>(reachable_) * world_.resolution() * world_.resolution();
}

}  // namespace autonav::sim
