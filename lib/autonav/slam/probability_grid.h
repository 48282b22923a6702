// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "autonav/core/geometry.h"
#include "autonav/core/pose2.h"

namespace autonav::slam {

// Cell probabilities are stored in 15 bits, as Cartographer does: 0 means "never
// observed", 1..32767 map linearly onto [kMinProbability, kMaxProbability]. Bounding the
// probabilities keeps one unlucky scan from ever making a cell certain, so later scans can still
// change it.
inline constexpr float kMinProbability = 0.1f;
inline constexpr float kMaxProbability = 0.9f;
inline constexpr uint16_t kUnknownValue = 0;
inline constexpr uint16_t kMaxValue = 32767;
// Set on a cell while one scan is inserted, so that a cell is updated at most once per scan (a hit
// is applied before the misses, and wins).
inline constexpr uint16_t kUpdateMarker = 1u << 15;

uint16_t ProbabilityToValue(float p);
// kMinProbability for an unknown cell: to a scan matcher unknown space is as bad as free space.
// Inline: the scan matchers call it for every point of every candidate pose.
inline float ValueToProbability(uint16_t value) {
  if (value == kUnknownValue) return kMinProbability;
  return kMinProbability +
         (kMaxProbability - kMinProbability) * static_cast<float>(value - 1) / (kMaxValue - 1);
}
inline float Odds(float p) { return p / (1 - p); }
inline float ProbabilityFromOdds(float odds) { return odds / (1 + odds); }

// The table that multiplies a cell's odds by `odds`: entry v is the new value (with the update
// marker set) of a cell whose value is v. An unknown cell takes the probability of `odds` itself.
std::vector<uint16_t> ComputeUpdateTable(float odds);

// A probability grid in some 2D frame that grows to whatever is inserted. Cell (i, j) has its
// lower-left corner at origin + (i, j) * resolution, j counted upwards.
class ProbabilityGrid {
 public:
  ProbabilityGrid(double resolution, core::Vec2 center, int initial_cells = 64);
  // A grid of exactly width x height cells with its lower-left corner at `origin`.
  static ProbabilityGrid Box(double resolution, core::Vec2 origin, int width, int height);

  double resolution() const { return resolution_; }
  core::Vec2 origin() const { return origin_; }
  int width() const { return width_; }
  int height() const { return height_; }

  bool InBounds(int i, int j) const { return i >= 0 && j >= 0 && i < width_ && j < height_; }
  // The cell holding p, possibly out of bounds.
  void CellOf(core::Vec2 p, int* i, int* j) const {
    *i = static_cast<int>(std::floor((p.x - origin_.x) / resolution_));
    *j = static_cast<int>(std::floor((p.y - origin_.y) / resolution_));
  }
  core::Vec2 CellCenter(int i, int j) const {
    return {origin_.x + (i + 0.5) * resolution_, origin_.y + (j + 0.5) * resolution_};
  }

  // Grows the grid (doubling, keeping every value) until p lies inside it.
  void GrowToInclude(core::Vec2 p);

  uint16_t value(int i, int j) const {
    return InBounds(i, j) ? static_cast<uint16_t>(cells_[Index(i, j)] & ~kUpdateMarker)
                          : kUnknownValue;
  }
  bool IsKnown(int i, int j) const { return value(i, j) != kUnknownValue; }
  float Probability(int i, int j) const { return ValueToProbability(value(i, j)); }
  // The same for a cell known to be in bounds (the interpolation's inner loop).
  float ProbabilityInBounds(int i, int j) const {
    return ValueToProbability(static_cast<uint16_t>(cells_[Index(i, j)] & ~kUpdateMarker));
  }
  void SetProbability(int i, int j, float p) { cells_[Index(i, j)] = ProbabilityToValue(p); }

  // Applies an update table to cell (i, j), which must be in bounds, unless the cell was already
  // updated since the last FinishUpdate(). Returns whether it changed.
  bool ApplyTable(int i, int j, const std::vector<uint16_t>& table);
  // Ends one scan's updates: clears the update markers.
  void FinishUpdate();

  // The smallest cell box holding every known cell: [i0, i1) x [j0, j1); empty when none is known.
  void KnownBounds(int* i0, int* j0, int* i1, int* j1) const;
  // Shrinks the grid to KnownBounds (cells keep their world positions): a grown grid is mostly
  // empty capacity, and a finished submap is never grown again.
  void CropToKnown();
  size_t bytes() const { return cells_.capacity() * sizeof(uint16_t); }

 private:
  size_t Index(int i, int j) const { return static_cast<size_t>(j) * width_ + i; }

  double resolution_;
  core::Vec2 origin_;
  int width_;
  int height_;
  std::vector<uint16_t> cells_;
  std::vector<size_t> updated_;
};

// The points (robot frame) that fall on a known cell of `grid` when the robot is at `pose`. A scan
// matched against a submap that saw only part of what the scan sees scores its other points as
// free space, and sliding them onto the submap's walls raises the score: the match is pulled
// towards the submap. Matching only these points leaves nothing to gain by sliding.
std::vector<core::Vec2> PointsOnKnownCells(const ProbabilityGrid& grid,
                                           const std::vector<core::Vec2>& points,
                                           const core::Pose2& pose);

}  // namespace autonav::slam
